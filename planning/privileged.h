#pragma once
/// Privileged information (DESIGN.md): ground truth the evaluator grants, off by default,
/// explicit, and recorded with every result row. The evaluator implements it from the
/// simulator; no agent code does. Two ways in: a policy that declares a privilege (ground_truth
/// asks TargetTable), and the scenario's `privileges` list, each entry of which swaps one of the
/// agent's modules for ground truth so that an ablation shows how much of the failure it causes.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/params.h"
#include "core/types.h"
#include "perception/tabletop.h"

namespace seekbench::planning {

/// The swaps of the scenario key `privileges`:
///   target_table  the search policy's choice is the table holding the object (if still a
///                 candidate);
///   perception    what is on the table in view: true segmentation and labels, for the
///                 inspections, the glimpses and the grasp's look;
///   localization  the true base pose instead of odometry corrected by scan matching;
///   grasp         the magic grasp (as Habitat's): once the arm has brought the open gripper to
///                 the object, the object nearest the gripper is attached to it if it lies
///                 within reach, whatever its width or the fingers' hold.
enum class Privilege { kTargetTable, kPerception, kLocalization, kGrasp };
const EnumNames<Privilege>& PrivilegeNames();

/// Which swaps are on.
struct PrivilegeSet {
  std::vector<Privilege> on;
  bool Has(Privilege p) const;
  /// "perception,localization": the names, comma-separated, in PrivilegeNames() order.
  std::string Text() const;
};

/// An object as the simulator knows it.
struct TrueObject {
  std::string label;
  Eigen::Vector3d centroid_W{0, 0, 0};  // its bounding box's centre
  Eigen::Vector3d extent_m{0, 0, 0};    // footprint (major, minor) and height
  double yaw_rad{0};                    // of the major axis
};

class Privileged {
 public:
  virtual ~Privileged() = default;
  /// The table that holds the object requested by `query`, if any.
  virtual std::optional<int> TargetTable(const std::string& query) const = 0;
  /// `localization`: the base's true pose now. @throws std::logic_error if not granted.
  virtual Pose2 TruePose() const;
  /// `perception`: the objects standing on `table` that `frame` shows (in the image and not
  /// hidden behind something nearer). @throws std::logic_error if not granted.
  virtual std::vector<TrueObject> ObjectsInView(const RgbdFrame& frame,
                                                const perception::TableRegion& table) const;
  /// `grasp`: attaches the object nearest the gripper to it if its centre is within reach;
  /// returns whether one was. It stays attached until released (or the person takes it).
  /// @throws std::logic_error if not granted.
  virtual bool AttachToGripper();
  /// `grasp`: lets the attached object go where it is (it falls, as physics has it).
  /// @throws std::logic_error if not granted.
  virtual void ReleaseFromGripper();
};

}  // namespace seekbench::planning
