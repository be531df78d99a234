#pragma once
/// The agent's tunables (planning/agent.h), apart from the Agent so that scenarios/ can bind
/// them (scenarios/scenario.h: the `agent` and `perception` sections) without the executive.

#include "perception/inspect.h"
#include "perception/table_detection.h"
#include "planning/arm_planner.h"
#include "planning/frontier.h"
#include "planning/grasp_planner.h"
#include "planning/occupancy_grid.h"
#include "planning/path_follower.h"
#include "planning/path_planner.h"
#include "planning/scan_matcher.h"

namespace seekbench::planning {

struct AgentParams {
  FollowerParams follower;
  GridParams grid;
  PathPlanParams plan;
  /// Attention, tabletop segmentation and recognition of one view (cloud stride included).
  perception::InspectParams inspect;
  double approach_distance_m{0.75};  // table edge to the robot's centre
  double head_settle_s{0.4};
  double head_tolerance_rad{0.02};
  /// A look (inspect, a grasp's look, waiting for the first base scan) gives up after this.
  double look_timeout_s{15.0};
  /// A glimpse that puts P(request on a table) at least this high diverts the robot there.
  double min_confidence{0.5};
  /// A label with at least this posterior is written into the world model.
  double min_likely_confidence{0.1};
  /// Verification's budget per visit of a table: at most verify_views places looked from, and no
  /// new view verify_s after the visit began. Found and absent are decided by the recognizer's
  /// fitted thresholds (perception/verification.h); undecided at the budget's end, the table is
  /// left.
  int verify_views{3};
  double verify_s{30.0};
  /// A table one frame does not hold from side to side (sweep_margin_px inside the image) is
  /// seen in up to sweep_frames frames, the head panned across it (planning/table_views.h); they
  /// count as one of verify_views.
  int sweep_frames{3};
  double sweep_margin_px{16.0};
  double nav_timeout_factor{3.0};  // give up on a table after this x the expected drive time
  /// While a visit is undecided (or a merged cluster may hide the request), look again from the
  /// table's other free side before moving on; then, while the best cluster for the request
  /// holds at least min_likely_confidence, closer at it: from closer_distance_m off the edge
  /// nearest it, the head aimed at it. So close, the head looks down so steeply that the arm,
  /// parked ahead of the torso, would hide the cluster: the robot turns to have it
  /// closer_bearing_rad to its left, and the head pans to it.
  bool second_view{true};
  double closer_distance_m{0.45};  // table edge to the robot's centre
  double closer_bearing_rad{M_PI / 2};
  /// Correct odometry by matching base-laser scans to the map's walls and furniture, at most
  /// every match_period_s; a match that would move the estimate more than max_jump_m is
  /// distrusted.
  bool localize{true};
  ScanMatchParams scan_match;
  double match_period_s{0.5};
  double max_jump_m{0.3};
  /// Mark what the base laser sees that the prior map does not show and replan around it.
  bool laser_obstacles{true};
  /// Laser points closer than this to the footprint stop motion toward them.
  double safety_distance_m{0.06};
  /// The map's walls, furniture and tables, and the cells where the laser saw an obstacle
  /// (kept after it has left the laser's view: the laser sees nothing behind the base), stop
  /// motion toward them closer than these to the footprint.
  double map_guard_distance_m{0.015};
  double seen_guard_distance_m{0.08};
  /// Laser points closer than this to the footprint slow the robot (FollowerParams' cautious).
  double cautious_distance_m{0.2};
  /// Stuck: moved less than stuck_distance_m in stuck_window_s while driving. The robot backs
  /// off for backoff_s and replans, at most max_recoveries times per view.
  double stuck_window_s{4.0};
  double stuck_distance_m{0.05};
  double backoff_s{1.5};
  int max_recoveries{2};
  int max_replans{12};  // per view, then the view is unreachable
  /// While driving, look at the tables the head camera sees (cognitive attention: 80% of the
  /// contour, 2 m), at most once per glimpse_period_s each; where the query is recognized on a
  /// table not yet searched, divert to it.
  bool glimpses{true};
  double glimpse_period_s{1.0};
  /// Keep what was recognized on tables from one query to the next (the world model's memory);
  /// off, every query starts from the prior map alone, as the thesis' tests did (ch. 9).
  bool remember_sightings{false};
  /// Deliver what was found: grasp it, carry it to whoever asked (where they said they are, else
  /// where the query began) and hand it over. Off, a query ends when the object is found (the
  /// thesis' search tests).
  bool deliver{false};
  /// Rank only: a query ends with the policy's first choice (logged "ask_oracle"); the robot
  /// does not move (the thesis' ch. 4 test of the PLSA).
  bool rank_only{false};
  GraspParams grasp;
  int max_grasp_attempts{3};  // arm grasps tried (from 3x as many base poses) before giving up
  double arm_move_s{1.5};     // per arm waypoint
  double gripper_close_s{1.0};
  double arm_settle_s{0.3};  // after each arm move
  /// The arm's way to a grasp's pre-grasp and from its lift back to the ready pose: planned
  /// around the table, the neighbours and the rest of what the grasp's look saw
  /// (planning/arm_planner.h); the descent and the lift are checked. Off: straight joint
  /// interpolation through the ready pose, unchecked.
  bool plan_arm{true};
  ArmPlanParams arm_plan;
  ArmSceneParams arm_scene;
  /// After lifting, fingers closer than this (each, m) hold nothing.
  double min_grip_opening_m{0.004};
  /// A finger pad whose touch sensor reads less than this touches nothing (N). An object held
  /// needs both pads on it; one carried is lost once neither pad has touched it for
  /// hold_lost_s (a slip).
  double min_touch_n{1.0};
  double hold_lost_s{0.3};
  /// After a slip the object is sought again where it was taken from and grasped again, up to
  /// max_regrasps times a query; then (or when it is not there) the query ends `slipped`.
  int max_regrasps{1};
  /// The hand-over to a person who told where their hands are (Caller): the base stops
  /// handover_reach_m from their palms, facing them; the arm brings the object over the palms
  /// and lowers it until its lowest point is handover_release_m above them, opens, rises
  /// handover_retreat_m, and backs the base handover_back_off_m away before folding (the fold
  /// swings the forearm out over where the palms are).
  double handover_reach_m{0.40};
  double handover_release_m{0.02};
  double handover_retreat_m{0.10};
  double handover_back_off_m{0.30};
  /// Carrying, the base faces where it drives until this much of the path is left
  /// (PathFollower::SetFaceTravel; 0: it faces the goal's heading all the way).
  double carry_face_travel_m{0.8};
  /// ... and turns toward its travel only where the hand and what it holds (their boxes'
  /// corners at the carry pose) keep this far off the map's walls, none beyond one
  /// (PathFollower::SetTurnGuard; negative: no guard).
  double carry_turn_margin_m{0.08};
  /// The drive to the person stops handover_approach_m short, facing them; the base covers the
  /// rest straight in at handover_drive_in_mps, within handover_drive_in_s.
  double handover_approach_m{0.40};
  double handover_drive_in_mps{0.10};
  double handover_drive_in_s{15.0};
  /// While the arm moves, the base servos back to where it began: this gain, within these.
  double station_gain_per_s{2.0};
  double station_max_speed_mps{0.05};
  double station_max_yaw_rate_radps{0.1};
  double grasp_look_match_m{0.12};  // the re-segmented object within this of the sighting
  /// ... or after an empty grasp, an object of its size (largest extent within this fraction)
  /// within grasp_look_rematch_m: the fingers may have pushed it.
  double grasp_look_rematch_m{0.3};
  double grasp_look_size_tolerance{0.4};
  /// The look before a grasp is taken this far behind the grasp pose: from closer, the
  /// tilting laser's housing hides the tabletop below the head.
  double grasp_look_back_m{0.35};
  /// ... and the base turns up to this far off the grasp's heading where that housing would
  /// still hide part of the object (the head pans to it).
  double grasp_look_turn_max_rad{0.6};
  /// At the grasp pose the base servos (station_gain_per_s) until within these of it, for at
  /// most grasp_align_s: the drive's goal tolerance turns the shoulder's heading to a grasp
  /// more than a slanted contact allows.
  double grasp_align_tolerance_m{0.008};
  double grasp_align_tolerance_rad{0.01};
  double grasp_align_s{3.0};
  /// Exploring (a prior map without its containers): while driving, one RGB-D frame every
  /// detect_period_s is searched for tables (perception/table_detection.h); a plane is a new
  /// table if it is large enough and stands on legs.
  FrontierParams frontier;
  perception::TableDetectionParams table_detection;
  double table_wall_margin_m{0.06};  // points this close to the map's walls are not searched
  double detect_period_s{1.0};
  int detect_cloud_stride{2};
  double min_table_side_m{0.3};
  double min_table_area_m2{0.12};
  /// A top is a table's if base-laser beams crossed at least this fraction of it (a solid
  /// block's top they never cross). A plane within merge_height_m of a found table's height
  /// and merge_gap_m of its top is a part of that table, unless their union would be more
  /// than max_merge_growth x their areas together (two tables side by side).
  double min_crossed_fraction{0.6};
  double merge_height_m{0.04};
  double merge_gap_m{0.15};
  double max_merge_growth{1.3};     // the merged top's area at most this x both parts' areas
  double merge_max_skew_rad{0.17};  // parts' headings (mod 90 deg) within this unite
  /// Camera points this far above the base laser's plane, up to camera_obstacle_max_z_m, and
  /// outside the footprint grown by camera_self_margin_m (the robot's own parts), mark the grid.
  double camera_obstacle_above_laser_m{0.05};
  double camera_obstacle_max_z_m{1.6};
  double camera_self_margin_m{0.06};
  double camera_obstacle_range_m{3.5};
  /// The PLSA (thesis ch. 4): every picture in which a table is in view by cognitive attention
  /// (inspect.attention: 80% of its contour, closer than 2 m), at most one per table every
  /// learn_period_s, adds the labels of what stands on it to that table's buffer of the last
  /// semantic_buffer_images pictures. keep_learning: also during queries (else only while
  /// learning passively).
  int semantic_buffer_images{30};
  double learn_period_s{1.0};
  bool keep_learning{true};
  /// When a request names no label the robot knows, it looks for the label most similar to
  /// the request (word vectors), if at least this similar.
  double min_label_similarity{0.2};
  /// Every tunable with its range (core/params.h), nested structs as sections, but for what
  /// the scenario sets in its other sections: inspect, min_confidence, min_likely_confidence,
  /// verify_views, verify_s and glimpses (`perception`), remember_sightings, deliver and
  /// rank_only (`queries`),
  /// semantic_buffer_images and keep_learning (`passive_learning`).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Section("follower", &follower);
    a->Section("grid", &grid);
    a->Section("plan", &plan);
    a->Visit("approach_distance_m", &approach_distance_m, 0.0, 7.5);
    a->Visit("head_settle_s", &head_settle_s, 0.0, 4.0);
    a->Visit("head_tolerance_rad", &head_tolerance_rad, 0.0, 3.2);
    a->Visit("look_timeout_s", &look_timeout_s, 0.5, 150.0);
    a->Visit("nav_timeout_factor", &nav_timeout_factor, 1.0, 30.0);
    a->Visit("second_view", &second_view);
    a->Visit("closer_distance_m", &closer_distance_m, 0.3, 7.5);
    a->Visit("closer_bearing_rad", &closer_bearing_rad, -2.6, 2.6);
    a->Visit("sweep_margin_px", &sweep_margin_px, 0.0, 200.0);
    a->Visit("localize", &localize);
    a->Section("scan_match", &scan_match);
    a->Visit("match_period_s", &match_period_s, 0.0, 5.0);
    a->Visit("max_jump_m", &max_jump_m, 0.0, 3.0);
    a->Visit("laser_obstacles", &laser_obstacles);
    a->Visit("safety_distance_m", &safety_distance_m, 0.0, 1.0);
    a->Visit("map_guard_distance_m", &map_guard_distance_m, 0.0, 1.0);
    a->Visit("seen_guard_distance_m", &seen_guard_distance_m, 0.0, 1.0);
    a->Visit("cautious_distance_m", &cautious_distance_m, 0.0, 2.0);
    a->Visit("stuck_window_s", &stuck_window_s, 0.0, 40.0);
    a->Visit("stuck_distance_m", &stuck_distance_m, 0.0, 1.0);
    a->Visit("backoff_s", &backoff_s, 0.0, 15.0);
    a->Visit("max_recoveries", &max_recoveries, 1, 20);
    a->Visit("max_replans", &max_replans, 1, 120);
    a->Visit("glimpse_period_s", &glimpse_period_s, 0.0, 10.0);
    a->Section("grasp", &grasp);
    a->Visit("max_grasp_attempts", &max_grasp_attempts, 1, 30);
    a->Visit("arm_move_s", &arm_move_s, 0.0, 15.0);
    a->Visit("gripper_close_s", &gripper_close_s, 0.0, 10.0);
    a->Visit("arm_settle_s", &arm_settle_s, 0.0, 3.0);
    a->Visit("plan_arm", &plan_arm);
    a->Section("arm_plan", &arm_plan);
    a->Section("arm_scene", &arm_scene);
    a->Visit("min_grip_opening_m", &min_grip_opening_m, 0.0, 1.0);
    a->Visit("min_touch_n", &min_touch_n, 0.0, 100.0);
    a->Visit("hold_lost_s", &hold_lost_s, 0.0, 10.0);
    a->Visit("max_regrasps", &max_regrasps, 0, 10);
    a->Visit("handover_reach_m", &handover_reach_m, 0.2, 1.0);
    a->Visit("handover_release_m", &handover_release_m, 0.0, 0.3);
    a->Visit("handover_retreat_m", &handover_retreat_m, 0.0, 0.5);
    a->Visit("handover_back_off_m", &handover_back_off_m, 0.0, 1.0);
    a->Visit("carry_face_travel_m", &carry_face_travel_m, 0.0, 10.0);
    a->Visit("carry_turn_margin_m", &carry_turn_margin_m, -1.0, 1.0);
    a->Visit("handover_approach_m", &handover_approach_m, 0.0, 2.0);
    a->Visit("handover_drive_in_mps", &handover_drive_in_mps, 0.01, 1.0);
    a->Visit("handover_drive_in_s", &handover_drive_in_s, 1.0, 120.0);
    a->Visit("station_gain_per_s", &station_gain_per_s, 0.0, 50.0);
    a->Visit("station_max_speed_mps", &station_max_speed_mps, 0.0, 1.0);
    a->Visit("station_max_yaw_rate_radps", &station_max_yaw_rate_radps, 0.0, 2.0);
    a->Visit("grasp_look_match_m", &grasp_look_match_m, 0.0, 1.2);
    a->Visit("grasp_look_rematch_m", &grasp_look_rematch_m, 0.0, 3.0);
    a->Visit("grasp_look_size_tolerance", &grasp_look_size_tolerance, 0.0, 10.0);
    a->Visit("grasp_look_back_m", &grasp_look_back_m, 0.0, 3.5);
    a->Visit("grasp_look_turn_max_rad", &grasp_look_turn_max_rad, 0.0, 1.5707963267948966);
    a->Visit("grasp_align_tolerance_m", &grasp_align_tolerance_m, 0.0, 0.5);
    a->Visit("grasp_align_tolerance_rad", &grasp_align_tolerance_rad, 0.0, 1.0);
    a->Visit("grasp_align_s", &grasp_align_s, 0.0, 60.0);
    a->Section("frontier", &frontier);
    a->Section("table_detection", &table_detection);
    a->Visit("table_wall_margin_m", &table_wall_margin_m, 0.0, 1.0);
    a->Visit("detect_period_s", &detect_period_s, 0.0, 10.0);
    a->Visit("detect_cloud_stride", &detect_cloud_stride, 1, 8);
    a->Visit("min_table_side_m", &min_table_side_m, 0.0, 3.0);
    a->Visit("min_table_area_m2", &min_table_area_m2, 0.0, 1.2);
    a->Visit("min_crossed_fraction", &min_crossed_fraction, 0.0, 1.0);
    a->Visit("merge_height_m", &merge_height_m, 0.0, 1.0);
    a->Visit("merge_gap_m", &merge_gap_m, 0.0, 1.5);
    a->Visit("max_merge_growth", &max_merge_growth, 1.0, 4.0);
    a->Visit("merge_max_skew_rad", &merge_max_skew_rad, 0.0, 3.2);
    a->Visit("camera_obstacle_above_laser_m", &camera_obstacle_above_laser_m, 0.0, 1.0);
    a->Visit("camera_obstacle_max_z_m", &camera_obstacle_max_z_m, 0.0, 16.0);
    a->Visit("camera_self_margin_m", &camera_self_margin_m, 0.0, 1.0);
    a->Visit("camera_obstacle_range_m", &camera_obstacle_range_m, 0.0, 35.0);
    a->Visit("learn_period_s", &learn_period_s, 0.0, 10.0);
    a->Visit("min_label_similarity", &min_label_similarity, 0.0, 1.0);
  }
};

}  // namespace seekbench::planning
