#pragma once
/// People in the home for deliveries: where one may stand or sit, and where their hands are.
/// A person is a kinematic body (scenes/mjcf_writer.cc writes it, sim::World moves it between
/// queries): a torso and head, standing or on a chair, and both hands held out together in
/// front, palms up, as a shallow tray the robot puts the object into. The tray's geometry is
/// the one the hand-over judge (eval/episode) checks and the one the request tells the robot.

#include <Eigen/Core>

#include "core/rng.h"
#include "scenes/scene_spec.h"

namespace seekbench::scenes {

/// A person's body, in their frame (x forward, the hands ahead; z up from the floor).
struct PersonBody {
  static constexpr double kTorsoRadius = 0.19;
  static constexpr double kStandingHeight = 1.70;  // to the top of the head
  static constexpr double kSeatHeight = 0.45;      // a seated person's chair
  static constexpr double kHandsForward = 0.36;    // the tray's centre ahead of the body
  static constexpr double kHandsHalfDepth = 0.10;  // along x
  static constexpr double kHandsHalfWidth = 0.14;  // along y
  static constexpr double kPalmThickness = 0.02;
  static constexpr double kRimHeight = 0.02;  // the thumbs and wrists around the tray
  /// The palms' upper surface above the floor: a standing person's hands below the waist, a
  /// seated one's above the knees (within the 4-DOF arm's reach from 0.4 m with a tall object
  /// held by its top).
  static double PalmTop(bool seated) { return seated ? 0.70 : 0.85; }
  /// The floor disc a person's body, chair and legs take (radius from the body's centre).
  static constexpr double kFootprintRadius = 0.36;
};

/// The centre of person `p`'s palms' upper surface, in W.
Eigen::Vector3d PalmCentreW(const Person& p);

/// Whether point `p_W` is over the palms: within the tray's outline (grown by `margin_m`) seen
/// from above, from `below_m` under the palm surface to `above_m` over it.
bool OverPalms(const Person& person, const Eigen::Vector3d& p_W, double margin_m, double below_m,
               double above_m);

/// Where the robot's base stands to hand person `p` something: `reach_m` ahead of their palms,
/// facing them.
Pose2 HandOverPose(const Person& p, double reach_m);

/// A free place for a person (seated if `seated`) inside some room, facing open floor where a
/// robot of `robot_radius_m` can stand anywhere from `reach_m` to `reach_m + approach_m` ahead
/// of the palms (it drives the last stretch straight in): clear of the walls, doorways,
/// furniture, tables (far enough that their approach stays free), hazards, the other people in
/// `spec` and the disc of `keep_clear_m` around `keep_clear_at`. @throws std::runtime_error if
/// none is found after bounded tries.
Pose2 SamplePersonPose(const SceneSpec& spec, bool seated, double robot_radius_m, double reach_m,
                       double approach_m, const Eigen::Vector2d& keep_clear_at, double keep_clear_m,
                       Rng* rng);

}  // namespace seekbench::scenes
