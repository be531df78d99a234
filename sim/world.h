#pragma once
/// The simulated world: owns mjModel and mjData (state), steps at a fixed timestep, and ends an
/// episode as diverged instead of letting MuJoCo auto-reset. The model is not constant: the
/// resting objects' carriers (sim/resting_objects.h) rewrite their geoms' types, sizes and
/// collision bits as objects wake and sleep, so copying mjData alone does not snapshot a world.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "core/mjcf_model.h"
#include "core/types.h"
#include "robots/shelly.h"
#include "sim/resting_objects.h"

namespace seekbench::sim {

enum class StepStatus { kOk, kDiverged };

/// Ground-truth pose of a free body.
struct BodyPose {
  Eigen::Vector3d position_W;
  Eigen::Quaterniond orientation_W;
};

class World {
 public:
  /// Compiles `mjcf_xml`. @throws std::runtime_error with MuJoCo's message on a bad model.
  World(const MjcfModel& mjcf, const robots::ShellyParams& robot);
  /// A model without asset files.
  World(const std::string& mjcf_xml, const robots::ShellyParams& robot);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel* model() const { return m_; }
  mjData* data() { return d_; }
  const mjData* data() const { return d_; }
  double time_s() const { return d_->time; }
  double timestep_s() const { return m_->opt.timestep; }

  /// Advances `n` physics steps. Returns kDiverged (and stops) as soon as MuJoCo raises a
  /// bad-qpos/qvel/qacc or contact/constraint-buffer warning; the reason is in diverged_reason().
  StepStatus Step(int n = 1);
  const std::string& diverged_reason() const { return diverged_reason_; }

  /// Places the base (ground truth) and zeroes its velocity.
  void SetBasePose(const Pose2& pose);
  Pose2 BasePose() const;
  /// True base velocity in W: vx, vy, wz.
  Eigen::Vector3d BaseVelocityWorld() const;
  /// Applies an agent command: the base twist (base frame) goes to the wheel controller, joint
  /// targets to the position servos (clamped to joint limits by MuJoCo's ctrlrange/limits).
  void ApplyCommand(const Command& cmd);
  /// Encoder readings.
  JointState ReadJoints() const;
  /// Target of the tilting-laser motor (driven by sim::TiltingLaser).
  void SetLaserTiltTarget(double tilt_rad);

  /// Id of a named object or -1.
  int BodyId(const std::string& name) const;
  int GeomId(const std::string& name) const;
  int CameraId(const std::string& name) const;
  BodyPose Body(int body_id) const;

  /// Settles the scene (robot holding its fold pose, objects coming to rest) for `seconds`.
  StepStatus Settle(double seconds);

  /// Resting objects (sim/resting_objects.h; models written with object carriers): objects
  /// whose centre is farther than `radius_m` from the robot (its base footprint and its arm's
  /// links) rest kinematically and cost no physics; nearer ones are simulated. 0 simulates
  /// every object (as far as carriers go). The default, 0.35 m, is more than half the largest
  /// object. No effect on models whose objects are plain free bodies.
  void SetSleepRadius(double radius_m);
  /// Contacts between the robot and anything but the floor (walls, furniture, objects, hazards).
  int RobotContacts() const;
  /// What the robot touches now (as RobotContacts counts), as "<other> (<robot part>)": the
  /// other geom's name, or its body's (a carrier is named by the object it carries), or
  /// "geom <id>"; the robot's geom or body; sorted, without repeats. Contacts of the hand and
  /// fingers with body `grasped_body` are left out.
  std::vector<std::string> RobotContactNames(int grasped_body = -1) const;
  /// The same for the arm alone (its mount, links, hand and fingers): what the arm touches now
  /// other than the floor, body `grasped_body` with the hand and fingers, and body
  /// `ignored_body` with any part (an object being carried, which may lean on the forearm).
  std::vector<std::string> ArmContactNames(int grasped_body = -1, int ignored_body = -1) const;
  /// Whether the hand or a finger touches body `body` now (an object simulated by a carrier
  /// counts as its object).
  bool HandTouches(int body) const;
  /// The gripper frame's origin (between the finger tips) in W.
  Eigen::Vector3d GripperPositionW() const;
  /// Takes object "obj_<index>" out of the home (a person took it from the robot): it rests
  /// on the floor far outside, where no sensor sees it.
  void RemoveObject(int index);
  /// The objects ("obj_<index>", by index, carriers counted as their objects) touching a geom
  /// of body `body` now, sorted, without repeats.
  std::vector<int> ObjectsTouching(int body) const;
  /// What body `body` (an object: its carrier counts as it) touches now other than the hand
  /// and the fingers: each other geom's name, or its body's, or "geom <id>"; sorted, without
  /// repeats.
  std::vector<std::string> ContactNamesBesidesHand(int body) const;
  /// A person's hands close on object "obj_<index>", as an equality constraint switched on at
  /// contact would hold it: it stays where it is now, kinematically, colliding with nothing,
  /// until RemoveObject. In a model without carriers (objects are plain free bodies) it is left
  /// to physics. @throws std::invalid_argument for an index without an object.
  void GiveToPerson(int index);
  /// Moves person body `name` (scenes/people.h, a mocap body) to stand or sit at `pose`.
  /// @throws std::invalid_argument if the model has no such person.
  void PlacePerson(const std::string& name, const Pose2& pose);
  /// The magic grasp (a privilege, planning/privileged.h; Habitat's "magic grasp"): object
  /// "obj_<index>" follows the gripper frame from now on, kinematically, at the pose it has in
  /// that frame now, and collides with nothing, until DetachFromGripper or RemoveObject. One
  /// object at a time: attaching another lets the first go. @throws std::invalid_argument for
  /// an index without an object.
  void AttachToGripper(int index);
  /// Lets the attached object go where it is (it falls, as physics has it).
  void DetachFromGripper();
  /// The object attached to the gripper, or -1.
  int attached_object() const { return attached_index_; }
  /// Objects resting kinematically now; simulated by a carrier; near but without a carrier.
  int sleeping() const;
  int carried() const;
  int uncarried() const;

 private:
  void UpdateSleep();
  // RobotContactNames' list without `ignored_body`, of the arm's contacts alone when
  // `arm_only`.
  std::vector<std::string> ContactNames(int grasped_body, int ignored_body, bool arm_only) const;
  bool IsArmBody(int body) const;
  bool IsHandBody(int body) const;  // the hand or a finger
  /// Puts the attached object at its grasp pose in the gripper frame.
  void FollowGripper();
  int JointQpos(const char* name) const;
  int JointDof(const char* name) const;
  int Actuator(const char* name) const;

  mjModel* m_{nullptr};
  mjData* d_{nullptr};
  robots::ShellyParams robot_;
  std::string diverged_reason_;
  std::unique_ptr<RestingObjects> resting_;
  double sleep_radius_m_{0.35};
  int floor_geom_{-1};
  int gripper_site_{-1}, robot_body_{-1}, arm_bodies_[3]{-1, -1, -1};
  int arm_base_body_{-1}, hand_body_{-1}, finger_bodies_[2]{-1, -1};
  int touch_adr_[2]{-1, -1};  // the finger pads' touch sensors in sensordata (-1: none)
  long long steps_{0};
  // The magic grasp: the attached object, its body, its pose in the gripper frame and, for a
  // free body, its geoms' collision bits while it is attached.
  int attached_index_{-1}, attached_body_{-1};
  Eigen::Isometry3d X_GO_{Eigen::Isometry3d::Identity()};
  std::vector<std::pair<int, std::pair<int, int>>> attached_collision_;
  // Cached indices.
  int qx_{-1}, qy_{-1}, qyaw_{-1}, vx_{-1}, vy_{-1}, vyaw_{-1};
  int a_vx_{-1}, a_vy_{-1}, a_wz_{-1}, a_pan_{-1}, a_tilt_{-1}, a_laser_{-1};
  std::vector<int> a_arm_, q_arm_;  // in robots::ArmJoints order
  int a_fl_{-1}, a_fr_{-1};
  int q_pan_{-1}, q_tilt_{-1}, q_laser_{-1}, q_fl_{-1};
};

}  // namespace seekbench::sim
