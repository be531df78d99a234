#pragma once
/// The behaviours that run the task plan's actions (executive.h has the table that picks one per
/// action kind). Each ends within a budget of its own or fails with a reason, commands no motion
/// toward a laser return inside the safety distance (AgentContext::Guard) and may be abandoned
/// at any tick.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "planning/arm_planner.h"
#include "planning/behaviour.h"
#include "planning/frontier.h"
#include "planning/grasp_planner.h"
#include "planning/path_follower.h"
#include "planning/search_policy.h"

namespace seekbench::planning {

/// Drives to a goal pose on the occupancy grid: replans when what the laser sees blocks the
/// path, backs off when stuck, gives up when out of time or out of replans. While searching it
/// asks for frames to glimpse at tables in passing (updaters.h) and, where the map lacks the
/// tables, to find them.
class Navigate : public Behaviour {
 public:
  /// What the drive is for: it names the drive's event and whether the robot searches on the way.
  enum class Purpose { kView, kSecondView, kWander, kGraspApproach, kPerson, kExplore };
  /// How the drive ended.
  enum class End { kRunning, kArrived, kBlocked, kTimedOut, kStuck, kNoPath, kTooManyReplans };
  struct Goal {
    Pose2 pose;
    Purpose purpose{Purpose::kView};
    int table{-1};              // the table the drive is for (events), -1 if none
    double arrive_within_m{0};  // > 0: already there if the robot is this close at the start
  };
  explicit Navigate(Goal goal) : goal_(goal) {}
  const char* name() const override { return "navigate"; }
  BehaviourResult Start(AgentContext& ctx, double t) override;
  BehaviourResult Tick(AgentContext& ctx, const Observation& obs, double dt, Command* cmd) override;
  void Abandon(AgentContext& ctx) override;
  End end() const { return end_; }
  const Goal& goal() const { return goal_; }
  bool searching() const;

 private:
  /// Plans to the goal and starts driving; false (logged) if no path. A non-empty `why` logs a
  /// replan instead of the drive's start.
  bool Drive(AgentContext& ctx, double t, const std::string& why);
  /// Plans again, keeping the replan and recovery counts and the drive time left.
  BehaviourResult Replan(AgentContext& ctx, double t, const std::string& why);
  BehaviourResult Fail(AgentContext& ctx, End end, const std::string& why, bool logged = false);
  /// The first point of the path from the carrot's segment on that the laser saw occupied.
  std::optional<Eigen::Vector2d> PathBlockedAt(const AgentContext& ctx) const;

  Goal goal_;
  End end_{End::kRunning};
  bool recovering_{false};
  int grid_revision_{-1};
  double start_s_{0}, budget_s_{0};
  int replans_{0}, recoveries_{0};
  Eigen::Vector2d anchor_{0, 0};
  double anchor_s_{0};
  Eigen::Vector2d backoff_dir_B_{0, 0};
  Eigen::Vector2d last_v_B_{0, 0};  // the base velocity last commanded
};

/// Looks at a table from where the robot stands and recognizes what is on it (thesis ch. 2-3):
/// aims the head, takes an RGB-D frame, crops it to the table (cognitive attention), segments
/// the tabletop and recognizes the objects, writing what it saw into the world model. The
/// request is found where it is the best label with min_confidence; where it is only likely, or
/// something was not recognized, the robot looks again from the table's other side (verify) and
/// accepts a best label from the last view. Ends Succeeded with "found" (a verified sighting),
/// "miss" (the table is searched) or, while learning, "inspected"; Failed if the other side is
/// out of reach or no frame came within look_timeout_s of aiming.
class Inspect : public Behaviour {
 public:
  explicit Inspect(int table) : table_(table) {}
  const char* name() const override { return "inspect"; }
  BehaviourResult Start(AgentContext& ctx, double t) override;
  BehaviourResult Tick(AgentContext& ctx, const Observation& obs, double dt, Command* cmd) override;
  void Abandon(AgentContext& ctx) override;

 private:
  /// What the frame shows; Running while another frame or view is on its way.
  BehaviourResult Perceive(AgentContext& ctx, const Observation& obs);
  /// The visit ends without the request found: `why` goes into the miss event.
  BehaviourResult Leave(AgentContext& ctx, double t, const std::string& why);

  int table_;
  std::size_t view_{0};  // index into the table's views
  int views_taken_{0};   // frames inspected in this visit
  bool capturing_{false};
  /// Where the head aims: the table's centre, or across it (TableSweep) when one frame does not
  /// hold it, or the cluster a closer look is for.
  std::vector<Eigen::Vector3d> sweep_;
  std::size_t sweep_frame_{0};
  std::optional<Eigen::Vector3d> aim_W_;
  double aim_start_s_{0}, start_s_{0};
  std::unique_ptr<Navigate> drive_;  // to another view
};

/// Joint and gripper targets reached one after another by linear interpolation.
class ArmMotion {
 public:
  struct Move {
    robots::ArmQ q;
    double gripper_m;
    double duration_s;
    bool settle{true};  // wait arm_settle_s after it (not between a planned path's waypoints)
  };
  /// A planned path's moves after its start, each in its time, settling only at the end.
  static std::vector<Move> PathMoves(const ArmPath& path, double gripper_m);
  void Start(std::vector<Move> moves, const robots::ArmQ& from, double gripper_from_m, double t);
  /// Writes this tick's arm command; true when the last move has settled.
  bool Tick(double t, double settle_s, Command* cmd);
  /// The move under way (0 first), moves().size() once all have settled.
  std::size_t move() const { return index_; }

 private:
  std::vector<Move> moves_;
  std::size_t index_{0};
  robots::ArmQ from_{};
  double gripper_from_m_{0.04};
  double start_s_{0};
};

/// Grasps the object accepted for the request (thesis ch. 6): completes its shape, synthesizes
/// grasps on it and plans base poses for them on the grid, drives behind one and looks again
/// (the object may have moved, the pose estimate is better there), picks the grasp of the same
/// approach on what it sees now whose way in is free (FCL), drives in, runs the arm and checks
/// that the fingers hold something. Tries the next base pose on any failure (a look without a
/// frame within look_timeout_s included), up to max_grasp_attempts arm grasps from at most three
/// times as many base poses. Fails with ungraspable (no grasp fits the object), no_grasp (no
/// base pose for any) or grasp_failed. With the `grasp` privilege the object is attached when the
/// open gripper reaches it (planning/privileged.h), in place of the fingers' hold and the width
/// check.
class Grasp : public Behaviour {
 public:
  /// @param rng completes the object and its neighbours (planning/arm_collision.h).
  explicit Grasp(Rng rng) : rng_(rng) {}
  const char* name() const override { return "grasp"; }
  BehaviourResult Start(AgentContext& ctx, double t) override;
  BehaviourResult Tick(AgentContext& ctx, const Observation& obs, double dt, Command* cmd) override;
  void Abandon(AgentContext& ctx) override;

 private:
  enum class Step { kApproach, kLook, kDriveIn, kAlign, kArm, kRetract };
  /// Drives toward the next base pose that has a path; Failed if none is left.
  BehaviourResult NextPose(AgentContext& ctx, double t);
  BehaviourResult Look(AgentContext& ctx, const Observation& obs, double t, Command* cmd);
  /// The grasp of the candidate's approach on what the look saw, its way in free of the
  /// obstacles; none if no such grasp (`why` counts each grasp's reason).
  std::optional<GraspSite> ChooseSite(AgentContext& ctx, const GraspCandidate& candidate,
                                      const Eigen::Vector3d& shift_W, std::string* why);
  /// At the base pose: the arm's moves, or the next pose if out of reach.
  BehaviourResult StartArm(AgentContext& ctx, const Observation& obs, double t);
  /// The moves of a grasp planned around what the look saw (AgentParams::plan_arm), or the
  /// reason there are none.
  std::string PlanArmMoves(AgentContext& ctx, const Pose2& pose, const robots::ArmQ& from,
                           const GraspSite& site, const GraspWaypoints& w,
                           std::vector<ArmMotion::Move>* moves, double t);
  /// The checks of the lift from joint angles `grasp`, holding the object (held_) closed on
  /// `site`: the look's obstacles but those the object already touches there.
  std::unique_ptr<ArmCollisionChecker> LiftChecker(const AgentContext& ctx, const Pose2& pose,
                                                   const GraspSite& site,
                                                   const robots::ArmQ& grasp) const;
  BehaviourResult ArmDone(AgentContext& ctx, const Observation& obs, double t);
  /// The base's twist back to where the arm's motion began: the arm's reaction and its contacts
  /// push the base, and the grasp was planned from there.
  void KeepStation(const AgentContext& ctx, Command* cmd) const;

  Step step_{Step::kApproach};
  int table_{-1};  // the table the object stands on
  GraspPlan grasps_;
  GraspSite site_;  // the grasp chosen at the look
  Pose2 station_;   // the grasp pose while aligning; where the base stood when the arm began
  std::string retract_failure_;  // after folding the arm: fail with this ("": the next pose)
  std::size_t index_{0};
  int attempts_{0};
  int poses_tried_{0};
  double step_start_s_{0};
  std::unique_ptr<Navigate> drive_;
  ArmMotion arm_;
  std::size_t close_move_{0};  // the move that closes the fingers
  ArmObstacles obstacles_;     // what the last look saw, but the object
  Rng rng_;
  robots::ArmQ carry_{};  // where the arm carries the object
  HeldBox held_;          // the object's box in the gripper frame, as planned
  // The `grasp` privilege: whether this arm motion asked for the magic grasp, and got it.
  bool attach_asked_{false}, attached_{false};
};

/// Gives the person the object: the base drives the last handover_approach_m straight in to
/// face the palms they said they hold out (Knowledge::caller) from handover_reach_m; the object
/// goes over them, lowered until its lowest point is handover_release_m above them, the hand opens,
/// rises and folds. Without a caller it holds the object out in front and lets go. Fails with
/// person_unreachable when the palms are out of the arm's reach from where the base stopped.
class HandOver : public Behaviour {
 public:
  const char* name() const override { return "hand_over"; }
  BehaviourResult Start(AgentContext& ctx, double t) override;
  BehaviourResult Tick(AgentContext& ctx, const Observation& obs, double dt, Command* cmd) override;
  void Abandon(AgentContext& ctx) override { ctx.k.letting_go = false; }

 private:
  enum class Step { kDriveIn, kLower, kOpen, kRise, kBackOff, kRetreat };
  /// At the hand-over pose: the arm's way over the palms, or Failed (person_unreachable).
  BehaviourResult StartArm(AgentContext& ctx, double t);
  ArmMotion arm_;
  Step step_{Step::kLower};
  Pose2 station_;  // where the base hands over from
  double step_start_s_{0};
  robots::ArmQ release_{}, above_{};  // the hand open over the palms, and higher
};

/// Drives to the nearest frontier of the grid's known space and looks from there (where the map
/// lacks the tables). Succeeds once there and looked, or when the frontier was explored on the
/// way or the path blocked (the nearest may be another now); Failed when none is reachable (then
/// the knowledge says the frontiers are exhausted), the drive failed (the frontier is
/// blacklisted) or no base scan came within look_timeout_s.
class Explore : public Behaviour {
 public:
  const char* name() const override { return "explore"; }
  BehaviourResult Start(AgentContext& ctx, double t) override;
  BehaviourResult Tick(AgentContext& ctx, const Observation& obs, double dt, Command* cmd) override;
  void Abandon(AgentContext& ctx) override;

 private:
  BehaviourResult Choose(AgentContext& ctx, double t);
  std::unique_ptr<Navigate> drive_;
  bool looking_{false};  // there: the frame comes with the next tick
  double start_s_{0};
};

/// Asks the search policy which table to search next (the thesis' oracle is one such policy)
/// and writes the answer into the world model as the sought object's `believed_at` edge. Done in
/// no time.
class AskPolicy : public Behaviour {
 public:
  /// `words`: the semantic model of the request, or null.
  AskPolicy(SearchPolicy* policy, Rng* rng, const perception::WordVectors* words)
      : policy_(policy), rng_(rng), words_(words) {}
  const char* name() const override { return "ask_policy"; }
  BehaviourResult Start(AgentContext& ctx, double t) override;
  BehaviourResult Tick(AgentContext& ctx, const Observation& obs, double dt, Command* cmd) override;

 private:
  SearchPolicy* policy_;
  Rng* rng_;
  const perception::WordVectors* words_;
};

}  // namespace seekbench::planning
