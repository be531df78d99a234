#include <sstream>

#include "robots/shelly.h"

namespace seekbench::robots {
namespace {

std::string RobotGeomAttrs() {
  std::ostringstream os;
  os << "contype=\"" << CollisionBits::kRobotType << "\" conaffinity=\""
     << CollisionBits::kRobotAffinity << "\" group=\"" << GeomGroups::kRobot << "\"";
  return os.str();
}

// One finger of the parallel gripper, sliding along the hand's +y (`dir` 1) or -y (-1). The
// pads: condim 4 adds torsional friction, so that an object held off its centre of mass does
// not pivot about the line between the two contacts.
std::string Finger(const ShellyParams& p, const char* side, int dir, const std::string& g) {
  std::ostringstream os;
  os << "          <body name=\"finger_" << side << "\" pos=\"" << p.hand_m - p.finger_half_m.x()
     << " 0 0\">\n"
     << "            <joint name=\"finger_" << side << "\" type=\"slide\" axis=\"0 " << dir
     << " 0\" range=\"0 " << p.gripper_max_m << "\" damping=\"10\"/>\n"
     << "            <geom name=\"robot_finger_" << side << "\" type=\"box\" size=\""
     << p.finger_half_m.x() << " " << p.finger_half_m.y() << " " << p.finger_half_m.z()
     << "\" density=\"8000\" condim=\"4\" friction=\"1 0.02 0.0001\" solref=\"0.004 1\" "
        "rgba=\"0.5 0.5 0.5 1\" "
     << g
     << "/>\n"
     // The touch sensor's volume: the pad grown by 2 mm, so that every contact point on it
     // counts.
     << "            <site name=\"" << ShellyNames::kTouchPrefix << side
     << "\" type=\"box\" size=\"" << p.finger_half_m.x() + 0.002 << " "
     << p.finger_half_m.y() + 0.002 << " " << p.finger_half_m.z() + 0.002
     << "\" group=\"5\" rgba=\"0 0 0 0\"/>\n"
     << "          </body>\n";
  return os.str();
}

// The arm's roll joints at `segment` (0 the shoulder, 1 the elbow, 2 the wrist), after its pitch:
// geared, so with armature, each about its link's x, damped and (ShellyActuatorMjcf) servoed as
// stiffly as the pitch joint there, so the arm does not sag sideways as it swings.
std::string Rolls(const ShellyParams& p, int segment, const char* indent) {
  std::ostringstream os;
  for (const ArmJoint& j : ArmJoints(p.arm)) {
    if (j.main >= 0 || j.segment != segment) continue;
    os << indent << "<joint name=\"" << j.name << "\" type=\"hinge\" axis=\"1 0 0\" range=\""
       << -p.arm_roll_limit_rad << " " << p.arm_roll_limit_rad << "\" damping=\""
       << (segment == 0   ? 20
           : segment == 1 ? 6
                          : 0.5)
       << "\" armature=\"0.02\"/>\n";
  }
  return os.str();
}

}  // namespace

std::string ShellyBodyMjcf(const ShellyParams& p) {
  const std::string g = RobotGeomAttrs();
  std::ostringstream os;
  const double base_half = 0.5 * p.base_height_m;
  os << "<body name=\"robot\" pos=\"0 0 0\">\n"
     << "  <joint name=\"base_x\" type=\"slide\" axis=\"1 0 0\" damping=\"5\"/>\n"
     << "  <joint name=\"base_y\" type=\"slide\" axis=\"0 1 0\" damping=\"5\"/>\n"
     << "  <joint name=\"base_yaw\" type=\"hinge\" axis=\"0 0 1\" damping=\"1\"/>\n"
     << "  <geom name=\"robot_base\" type=\"cylinder\" size=\"" << p.base_radius_m << " "
     << base_half << "\" pos=\"0 0 " << p.base_clearance_m + base_half << "\" mass=\""
     << p.base_mass_kg << "\" rgba=\"0.25 0.25 0.3 1\" " << g << "/>\n"
     << "  <geom name=\"robot_torso\" type=\"box\" size=\"" << p.torso_half_m.x() << " "
     << p.torso_half_m.y() << " " << 0.5 * (p.torso_top_m - p.base_height_m) << "\" pos=\""
     << p.torso_forward_m << " 0 " << 0.5 * (p.torso_top_m + p.base_height_m)
     << "\" mass=\"8\" rgba=\"0.85 0.85 0.88 1\" " << g << "/>\n"
     << "  <geom name=\"robot_neck\" type=\"cylinder\" size=\"0.03 "
     << 0.5 * (p.head_pan_height_m - p.torso_top_m) << "\" pos=\"0 0 "
     << 0.5 * (p.head_pan_height_m + p.torso_top_m) << "\" mass=\"0.5\" rgba=\"0.3 0.3 0.3 1\" "
     << g << "/>\n"
     << "  <site name=\"" << ShellyNames::kBaseLaserSite << "\" pos=\"" << p.base_laser_forward_m
     << " 0 " << p.base_laser_height_m
     << "\" size=\"0.03\" rgba=\"0.9 0.2 0.2 1\" group=\"2\"/>\n"
     // Pan-tilt head with the RGB-D camera (MuJoCo cameras look along -z with +y up).
     << "  <body name=\"head_pan\" pos=\"0 0 " << p.head_pan_height_m << "\">\n"
     << "    <joint name=\"head_pan\" type=\"hinge\" axis=\"0 0 1\" range=\""
     << -p.head_pan_limit_rad << " " << p.head_pan_limit_rad << "\" damping=\"0.5\"/>\n"
     << "    <geom type=\"sphere\" size=\"0.03\" mass=\"0.2\" rgba=\"0.3 0.3 0.3 1\" " << g
     << "/>\n"
     << "    <body name=\"head_tilt\">\n"
     << "      <joint name=\"head_tilt\" type=\"hinge\" axis=\"0 1 0\" range=\""
     << p.head_tilt_min_rad << " " << p.head_tilt_max_rad << "\" damping=\"0.5\"/>\n"
     << "      <geom name=\"robot_head\" type=\"box\" size=\"0.035 0.14 0.025\" pos=\""
     << p.camera_forward_m - 0.04 << " 0 " << p.camera_up_m
     << "\" mass=\"0.5\" rgba=\"0.1 0.1 0.1 1\" " << g << "/>\n"
     << "      <camera name=\"" << ShellyNames::kCamera << "\" pos=\"" << p.camera_forward_m
     << " 0 " << p.camera_up_m << "\" xyaxes=\"0 -1 0 0 0 1\" fovy=\""
     << p.camera_fovy_rad * 180.0 / M_PI << "\"/>\n"
     << "    </body>\n"
     << "  </body>\n"
     // The 2D laser on its tilting motor (thesis ch. 2).
     << "  <body name=\"tilt_laser_body\" pos=\"" << p.tilt_laser_forward_m << " 0 "
     << p.tilt_laser_height_m << "\">\n"
     << "    <joint name=\"laser_tilt\" type=\"hinge\" axis=\"0 1 0\" range=\""
     << -p.tilt_laser_limit_rad << " " << p.tilt_laser_limit_rad << "\" damping=\"0.2\"/>\n"
     << "    <geom type=\"box\" size=\"0.03 0.03 0.03\" mass=\"0.3\" rgba=\"0.8 0.5 0.1 1\" " << g
     << "/>\n"
     << "    <site name=\"" << ShellyNames::kTiltLaserSite
     << "\" pos=\"0 0 0\" size=\"0.02\" group=\"2\"/>\n"
     << "  </body>\n"
     // The arm: shoulder yaw, shoulder pitch, elbow, wrist (and the rolls of ArmJoints), and a
     // parallel gripper.
     << "  <body name=\"arm_base\" pos=\"" << p.arm_mount_B.x() << " " << p.arm_mount_B.y() << " "
     << p.arm_mount_B.z() << "\">\n"
     << "    <joint name=\"shoulder_yaw\" type=\"hinge\" axis=\"0 0 1\" range=\""
     << p.arm_min_rad[0] << " " << p.arm_max_rad[0] << "\" damping=\"10\"/>\n"
     << "    <geom type=\"sphere\" size=\"0.045\" mass=\"0.5\" rgba=\"0.2 0.4 0.8 1\" " << g
     << "/>\n"
     << "    <body name=\"upper_arm\">\n"
     << "      <joint name=\"shoulder_pitch\" type=\"hinge\" axis=\"0 1 0\" range=\""
     << p.arm_min_rad[1] << " " << p.arm_max_rad[1] << "\" damping=\"20\"/>\n"
     << Rolls(p, 0, "      ") << "      <geom type=\"capsule\" fromto=\"0 0 0 " << p.upper_arm_m
     << " 0 0\" size=\"" << p.upper_arm_radius_m << "\" density=\"300\" rgba=\"0.2 0.4 0.8 1\" "
     << g << "/>\n"
     << "      <body name=\"forearm\" pos=\"" << p.upper_arm_m << " 0 0\">\n"
     << "        <joint name=\"elbow\" type=\"hinge\" axis=\"0 1 0\" range=\"" << p.arm_min_rad[2]
     << " " << p.arm_max_rad[2] << "\" damping=\"6\"/>\n"
     << Rolls(p, 1, "        ") << "        <geom type=\"capsule\" fromto=\"0 0 0 " << p.forearm_m
     << " 0 0\" size=\"" << p.forearm_radius_m << "\" density=\"300\" rgba=\"0.2 0.4 0.8 1\" " << g
     << "/>\n"
     << "        <body name=\"hand\" pos=\"" << p.forearm_m << " 0 0\">\n"
     << "          <joint name=\"wrist\" type=\"hinge\" axis=\"0 1 0\" range=\"" << p.arm_min_rad[3]
     << " " << p.arm_max_rad[3] << "\" damping=\"0.5\"/>\n"
     << Rolls(p, 2, "          ") << "          <geom name=\"robot_hand\" type=\"box\" size=\""
     << p.hand_half_m.x() << " " << p.hand_half_m.y() << " " << p.hand_half_m.z() << "\" pos=\""
     << p.hand_half_m.x()
     << " 0 0\" density=\"300\" "
        "rgba=\"0.3 0.3 0.3 1\" "
     << g << "/>\n"
     << "          <site name=\"" << ShellyNames::kGripperSite << "\" pos=\"" << p.hand_m
     << " 0 0\" size=\"0.01\" group=\"2\"/>\n"
     << Finger(p, "left", 1, g) << Finger(p, "right", -1, g) << "        </body>\n"
     << "      </body>\n"
     << "    </body>\n"
     << "  </body>\n"
     << "</body>\n";
  return os.str();
}

std::string ShellyActuatorMjcf(const ShellyParams& p) {
  std::ostringstream os;
  const double force = 4.0 * (p.base_mass_kg + 15.0) * p.max_accel_mps2;
  os << "<velocity name=\"base_vx\" joint=\"base_x\" kv=\"3000\" ctrllimited=\"true\" ctrlrange=\""
     << -p.max_speed_mps << " " << p.max_speed_mps << "\" forcelimited=\"true\" forcerange=\""
     << -force << " " << force << "\"/>\n"
     << "<velocity name=\"base_vy\" joint=\"base_y\" kv=\"3000\" ctrllimited=\"true\" ctrlrange=\""
     << -p.max_speed_mps << " " << p.max_speed_mps << "\" forcelimited=\"true\" forcerange=\""
     << -force << " " << force << "\"/>\n"
     << "<velocity name=\"base_wz\" joint=\"base_yaw\" kv=\"150\" ctrllimited=\"true\" ctrlrange=\""
     << -p.max_yaw_rate_radps << " " << p.max_yaw_rate_radps << "\"/>\n"
     << "<position name=\"head_pan\" joint=\"head_pan\" kp=\"20\"/>\n"
     << "<position name=\"head_tilt\" joint=\"head_tilt\" kp=\"20\"/>\n"
     << "<position name=\"laser_tilt\" joint=\"laser_tilt\" kp=\"10\"/>\n"
     << "<position name=\"shoulder_yaw\" joint=\"shoulder_yaw\" kp=\"500\"/>\n"
     << "<position name=\"shoulder_pitch\" joint=\"shoulder_pitch\" kp=\"2000\"/>\n"
     << "<position name=\"elbow\" joint=\"elbow\" kp=\"1000\"/>\n"
     << "<position name=\"wrist\" joint=\"wrist\" kp=\"100\"/>\n";
  for (const ArmJoint& j : ArmJoints(p.arm)) {
    if (j.main >= 0) continue;
    os << "<position name=\"" << j.name << "\" joint=\"" << j.name << "\" kp=\""
       << (j.segment == 0   ? 2000
           : j.segment == 1 ? 1000
                            : 100)
       << "\"/>\n";
  }
  // Stiff finger servos that saturate at the force limit on anything wider than a centimetre.
  for (const char* side : {"left", "right"}) {
    os << "<position name=\"finger_" << side << "\" joint=\"finger_" << side
       << "\" kp=\"2500\" forcelimited=\"true\" forcerange=\"" << -p.gripper_force_n << " "
       << p.gripper_force_n << "\"/>\n";
  }
  return os.str();
}

std::string ShellySensorMjcf() {
  std::ostringstream os;
  for (const char* side : {"left", "right"}) {
    os << "<touch name=\"" << ShellyNames::kTouchPrefix << side << "\" site=\""
       << ShellyNames::kTouchPrefix << side << "\"/>\n";
  }
  return os.str();
}

}  // namespace seekbench::robots
