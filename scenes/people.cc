#include "scenes/people.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace seekbench::scenes {
namespace {

// Whether the floor disc of radius `keep_m` at `p` is inside one room and clear of walls,
// furniture, hazards and people; tables are kept `table_keep_m` away.
bool Clear(const SceneSpec& spec, const Eigen::Vector2d& p, double keep_m, double table_keep_m) {
  const int room = RoomAt(spec, p);
  if (room < 0) return false;
  const Rect& r = spec.rooms[room].rect;
  if (p.x() - keep_m < r.x0_m || p.x() + keep_m > r.x1_m || p.y() - keep_m < r.y0_m ||
      p.y() + keep_m > r.y1_m) {
    return false;
  }
  for (const auto& w : spec.walls) {
    if (DistanceToSegment(p, w.a, w.b) <= keep_m + 0.5 * w.thickness_m) return false;
  }
  for (const auto& t : spec.tables) {
    if (DistanceToRect(t.pose, t.length_m, t.width_m, p) <= table_keep_m) return false;
  }
  for (const auto& f : spec.furniture) {
    if (DistanceToRect(f.pose, f.length_m, f.width_m, p) <= keep_m) return false;
  }
  for (const auto& h : spec.hazards) {
    if (DistanceToRect(h.pose, h.length_m, h.width_m, p) <= keep_m) return false;
  }
  for (const auto& o : spec.people) {
    if ((o.pose.position() - p).norm() <= keep_m + PersonBody::kFootprintRadius) return false;
  }
  return true;
}

Eigen::Vector2d Heading(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }

}  // namespace

Eigen::Vector3d PalmCentreW(const Person& p) {
  const Eigen::Vector2d xy =
      p.pose.position() + PersonBody::kHandsForward * Heading(p.pose.yaw_rad);
  return {xy.x(), xy.y(), PersonBody::PalmTop(p.seated)};
}

bool OverPalms(const Person& person, const Eigen::Vector3d& p_W, double margin_m, double below_m,
               double above_m) {
  const Eigen::Vector3d c = PalmCentreW(person);
  const Eigen::Vector2d d = p_W.head<2>() - c.head<2>();
  const Eigen::Vector2d u = Heading(person.pose.yaw_rad);
  const double along = d.dot(u), across = d.x() * -u.y() + d.y() * u.x();
  const double dz = p_W.z() - c.z();
  return std::abs(along) <= PersonBody::kHandsHalfDepth + margin_m &&
         std::abs(across) <= PersonBody::kHandsHalfWidth + margin_m && dz >= -below_m &&
         dz <= above_m;
}

Pose2 HandOverPose(const Person& p, double reach_m) {
  const Eigen::Vector2d u = Heading(p.pose.yaw_rad);
  const Eigen::Vector2d at = PalmCentreW(p).head<2>() + reach_m * u;
  return Pose2{at.x(), at.y(), std::remainder(p.pose.yaw_rad + M_PI, 2 * M_PI)};
}

Pose2 SamplePersonPose(const SceneSpec& spec, bool seated, double robot_radius_m, double reach_m,
                       double approach_m, const Eigen::Vector2d& keep_clear_at, double keep_clear_m,
                       Rng* rng) {
  constexpr double kMargin = 0.15;    // beyond the robot's radius where it stands
  constexpr double kTableKeep = 1.4;  // a table's approach poses and the way to them stay free
  constexpr double kDoorKeep = 1.2;   // from a doorway's centre: nobody stands in a door
  const double body_keep = PersonBody::kFootprintRadius;
  for (int attempt = 0; attempt < 20000; ++attempt) {
    const Room& room = spec.rooms[rng->UniformInt(0, static_cast<int>(spec.rooms.size()) - 1)];
    const Eigen::Vector2d p(rng->Uniform(room.rect.x0_m + body_keep, room.rect.x1_m - body_keep),
                            rng->Uniform(room.rect.y0_m + body_keep, room.rect.y1_m - body_keep));
    const double yaw = rng->Uniform(-M_PI, M_PI);
    if ((p - keep_clear_at).norm() <= keep_clear_m + body_keep) continue;
    bool door_free = true;
    for (const auto& d : spec.doors) door_free = door_free && (p - d.center).norm() > kDoorKeep;
    if (!door_free || !Clear(spec, p, body_keep, kTableKeep)) continue;
    const Person person{"", Pose2{p.x(), p.y(), yaw}, seated};
    const Eigen::Vector2d mid = 0.5 * (p + HandOverPose(person, reach_m).position());
    bool room_to_stand = Clear(spec, mid, 0.3, 0.3);
    for (int k = 0; k <= 4 && room_to_stand; ++k) {
      const Eigen::Vector2d stand =
          HandOverPose(person, reach_m + 0.25 * k * approach_m).position();
      room_to_stand = RoomAt(spec, stand) == RoomAt(spec, p) &&
                      (stand - keep_clear_at).norm() > keep_clear_m + robot_radius_m &&
                      Clear(spec, stand, robot_radius_m + kMargin, robot_radius_m + kMargin);
    }
    if (room_to_stand) return person.pose;
  }
  throw std::runtime_error("scene " + spec.name + " (seed " + std::to_string(rng->seed()) +
                           "): no free place for a person to stand or sit");
}

}  // namespace seekbench::scenes
