#pragma once
/// The stages of a fetch as the judge sees them in the world (HomeRobot OVMM's funnel): found
/// (the robot reported the target), picked (the target lifted 5 cm above where it rested and
/// held there by the hand for 2 s), carried (brought over the person's palms in the hand, with
/// no drop since the pick), delivered (the target rests in the person's palms once the hand has
/// gone). Nothing here flows back to the agent.

#include <optional>

namespace seekbench::eval {

struct PickParams {
  double lift_m{0.05};  // above the target's height at the query's start
  double hold_s{2.0};   // lifted and in the hand this long: picked
  /// Out of the hand this long after a pick: a drop. Shorter gaps are contacts flickering
  /// while the fingers hold.
  double drop_s{0.5};
};

/// Each stage's sim time from the query's start (nullopt: not reached), with what happened on
/// the way.
struct FetchStages {
  std::optional<double> found_s, picked_s, carried_s, delivered_s;
  int grasp_attempts{0};  // arm grasps that closed the fingers (held something or not)
  int drops{0};           // the target out of the hand after a pick, before the person took it
  int arm_collisions{0};  // contacts begun between the arm and anything but the target
};

/// Follows the target's height and hold from control tick to control tick.
class PickWatch {
 public:
  PickWatch(double query_start_s, double rest_z_m, const PickParams& params = {});
  /// The target's centre height at sim time t and whether the hand holds it (the hand or a finger
  /// touches it, or the magic grasp has it). Returns what changed: a pick, a drop, or nothing.
  enum class Change { kNone, kPicked, kDropped };
  Change Update(double t, double z_m, bool in_hand);
  /// The query ended: a picked target out of the hand now (for less than drop_s: the agent
  /// noticed first) is a drop.
  Change EndQuery();
  /// When the target was first picked, from the query's start.
  std::optional<double> picked_s() const { return picked_s_; }
  int drops() const { return drops_; }
  /// Picked, and not dropped since.
  bool holding() const { return holding_; }
  /// The target reached the person's hands: it is theirs, and nothing after is a drop.
  void HandOver() { handed_ = true; }

 private:
  Change Drop();

  const double start_s_, rest_z_m_;
  const PickParams params_;
  std::optional<double> up_since_, out_since_, picked_s_;
  bool holding_{false}, handed_{false};
  int drops_{0};
};

}  // namespace seekbench::eval
