#pragma once
/// Objects at rest cost no physics, as in engines that put bodies to sleep: in a model written
/// with carriers (scenes::MjcfOptions::object_carriers), every object is a kinematic (mocap)
/// body with only its visual geom, its collision primitives kept as custom numeric data
/// ("obj_<i>_col"); when the robot's base or arm comes within the clearance, a free
/// "carrier" body takes over its pose, mass and collision primitives and MuJoCo simulates it;
/// when it is at rest again and the robot has gone, its pose returns to the kinematic body and
/// the carrier is parked. Carriers go to the near objects closest to the gripper first; a near
/// object left without one (all busy) does not collide and is counted as uncarried().
/// Decisions depend only on the state, so runs are deterministic.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

namespace seekbench::sim {

class RestingObjects {
 public:
  /// Finds the objects ("obj_<i>" mocap bodies) and carriers ("carrier_<k>") of `m`.
  /// active() is false for a model without carriers (objects are plain free bodies).
  RestingObjects(mjModel* m, mjData* d);

  bool active() const { return active_; }
  /// Where the robot is: its base (a disc in the floor plane) and its arm as segments.
  struct Robot {
    Eigen::Vector2d base_xy;
    double base_radius_m;
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> arm;  // last one ends at the gripper
  };
  /// Objects whose centre is more than `clearance_m` from the robot (the base disc, seen from
  /// above, and every arm segment) rest; 0 wakes every object (as far as carriers go).
  void Update(const Robot& robot, double clearance_m);
  /// After each mj_step: carried objects' kinematic bodies and visual geoms follow their
  /// carriers; parked carriers hover.
  void Sync();

  /// The body of the object carrier body `body` carries now, or -1 (not a busy carrier).
  int CarriedObjectBody(int body) const;
  /// The magic grasp (World::AttachToGripper): object body `object_body` is held, or let go.
  /// A held object loses its carrier, rests kinematically wherever Place puts it and is never
  /// woken; let go, a carrier takes it at the next Update wherever it is (it falls), and from
  /// then on it is an object like any other.
  void Hold(int object_body, bool held);
  /// Puts resting object body `object_body` at `pos` (W) with orientation `quat`.
  void Place(int object_body, const mjtNum pos[3], const mjtNum quat[4]);

  /// Takes object body `object_body` out of the scene: its carrier (if any) is parked and the
  /// object rests at `position_W` (far outside the home: a person took it).
  void Remove(int object_body, const Eigen::Vector3d& position_W);

  int resting() const;
  int carried() const;
  /// Near objects without a carrier now (more near objects than carriers).
  int uncarried() const { return uncarried_; }

 private:
  struct Primitive {
    int type;
    mjtNum pos[3], quat[4], size[3], friction;
  };
  struct Object {
    int body{-1}, mocap{-1};
    std::vector<Primitive> primitives;
    std::vector<int> visuals;
    int carrier{-1};
    bool held{false};
    bool wake{false};  // let go: simulated from the next Update on, however far from the robot
  };
  struct Carrier {
    int body{-1}, qpos{-1}, dof{-1};
    std::vector<int> geoms;
    int object{-1};
  };
  void Take(int object, int carrier);
  void Release(int object);
  void Park(Carrier* c);
  void Follow(const Object& o, const Carrier& c);
  Object* Find(int object_body);

  mjModel* m_;
  mjData* d_;
  bool active_{false};
  std::vector<Object> objects_;
  std::vector<Carrier> carriers_;
  int uncarried_{0};
};

}  // namespace seekbench::sim
