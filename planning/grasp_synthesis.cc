#include "planning/grasp_synthesis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "planning/grasp_planner.h"

namespace seekbench::planning {

Eigen::Matrix3d GripperRotation(double azimuth_rad, double pitch_rad) {
  // The arm's chain: the shoulder's yaw about z, then the pitches about the local y
  // (robots/shelly_kinematics.cc), so x turns toward -z as the pitch grows.
  return (Eigen::AngleAxisd(azimuth_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Eigen::Isometry3d GraspSite::X_WG() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = GripperRotation(azimuth_rad, pitch_rad);
  X.translation() = tip_W;
  return X;
}

Eigen::Vector3d GraspSite::Approach() const {
  return GripperRotation(azimuth_rad, pitch_rad).col(0);
}

std::string GraspRejections::Describe() const {
  std::ostringstream s;
  s << fragile << " not robust to the heading, " << too_wide << " too wide for the gripper, "
    << no_contact << " without a contact, " << slips << " slipping off a slanted contact, "
    << short_of_widest << " closing short of the widest part, " << hand_collides
    << " with the hand in the way, " << too_low << " too low over the table";
  return s.str();
}

namespace {

// The points in the grasp's frame orientation, relative to the object's centre.
std::vector<Eigen::Vector3d> InGripperAxes(const std::vector<Eigen::Vector3d>& points_W,
                                           const Eigen::Vector3d& centre_W,
                                           const Eigen::Matrix3d& R_WG) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(points_W.size());
  const Eigen::Matrix3d R_GW = R_WG.transpose();
  for (const auto& p : points_W) out.push_back(R_GW * (p - centre_W));
  return out;
}

// Where along the approach (x) the slab |z - v_m| <= half_z between entry and back is widest
// across the fingers (y), in 5 mm bins; the nearest to the entry of bins within 1 mm.
double WidestAlongApproach(const std::vector<Eigen::Vector3d>& p_G, double v_m, double half_z,
                           double entry, double back) {
  constexpr double kBin = 0.005;
  const int bins = std::max(1, static_cast<int>(std::ceil((back - entry) / kBin)) + 1);
  std::vector<double> lo(bins, std::numeric_limits<double>::infinity()),
      hi(bins, -std::numeric_limits<double>::infinity());
  for (const auto& p : p_G) {
    if (std::abs(p.z() - v_m) > half_z) continue;
    const int b = std::min(bins - 1, static_cast<int>((p.x() - entry) / kBin));
    lo[b] = std::min(lo[b], p.y());
    hi[b] = std::max(hi[b], p.y());
  }
  double widest_x = entry, widest = 0;
  for (int b = 0; b < bins; ++b) {
    if (hi[b] - lo[b] > widest + 0.001) {
      widest = hi[b] - lo[b];
      widest_x = entry + (b + 0.5) * kBin;
    }
  }
  return widest_x;
}

std::optional<GraspSite> Evaluate(const std::vector<Eigen::Vector3d>& p_G,
                                  const Eigen::Vector3d& centre_W, double table_z_m,
                                  double azimuth_rad, double pitch_rad, double v_m,
                                  const Eigen::Matrix3d& R_WG, const robots::ShellyParams& robot,
                                  const GraspParams& params, bool any_width, GraspRejections* why) {
  const double finger_half_z = robot.finger_half_m.z(), finger_l = robot.finger_length_m;
  // Where the approach first meets the slab, and how deep the slab is along it.
  double entry = std::numeric_limits<double>::infinity(), back = -entry;
  for (const auto& p : p_G) {
    if (std::abs(p.z() - v_m) > finger_half_z) continue;
    entry = std::min(entry, p.x());
    back = std::max(back, p.x());
  }
  if (!std::isfinite(entry)) {
    ++why->no_contact;
    return std::nullopt;
  }
  // Deep enough that the fingers reach past the slab's widest part by past_widest_m: on a
  // round part a contact at the finger tips' edge creeps off them when lifted.
  const double widest_x = WidestAlongApproach(p_G, v_m, finger_half_z, entry, back);
  double depth =
      std::max(params.depth_fraction * (back - entry), widest_x + params.past_widest_m - entry);
  depth = std::min({params.max_depth_m, depth, finger_l - 0.005});
  // The open fingers' and the palm's lowest points above the table (G's z tilts with the pitch).
  const double s = std::sin(pitch_rad), c = std::cos(pitch_rad);
  const double lowest_below_tip =
      std::max(c * finger_half_z, c * robot.hand_half_m.z() - s * finger_l);
  const Eigen::Vector3d entry_W = centre_W + R_WG * Eigen::Vector3d(entry, 0, v_m);
  const double floor_z = table_z_m + params.table_clearance_m + lowest_below_tip;
  if (entry_W.z() - s * depth < floor_z) {
    depth = s > 1e-6 ? (entry_W.z() - floor_z) / s : -1.0;
  }
  if (depth < params.min_depth_m) {
    ++why->too_low;
    return std::nullopt;
  }
  const double tip_x = entry + depth;
  // The contact: the slab between the finger faces.
  // Its extremes across the fingers, per half of the fingers' height: their slope along the
  // fingers' face is the contact normals' tilt off the closing axis (a box's corner: 1).
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::array<double, 2> lo{kInf, kInf}, hi{-kInf, -kInf};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int contacts = 0;
  for (const auto& p : p_G) {
    if (std::abs(p.z() - v_m) > finger_half_z || p.x() > tip_x || p.x() < tip_x - finger_l) {
      continue;
    }
    const int half = p.z() < v_m ? 0 : 1;
    lo[half] = std::min(lo[half], p.y());
    hi[half] = std::max(hi[half], p.y());
    sum += p;
    ++contacts;
  }
  // Both halves of the fingers' height on the object (not its edge), and something to close on.
  const double y0 = std::min(lo[0], lo[1]), y1 = std::max(hi[0], hi[1]);
  const double width = y1 - y0, mid_y = 0.5 * (y0 + y1);
  if (contacts < params.min_contact_points || !std::isfinite(lo[0]) || !std::isfinite(lo[1]) ||
      width < params.min_width_m) {
    ++why->no_contact;
    return std::nullopt;
  }
  if (width > GripperOpening(robot, params) && !any_width) {
    ++why->too_wide;
    return std::nullopt;
  }
  if (std::max(std::abs(lo[1] - lo[0]), std::abs(hi[1] - hi[0])) >
      params.max_contact_slope * finger_half_z) {
    ++why->slips;
    return std::nullopt;
  }
  // Approaching from the side, the fingers must close at or past the slab's widest part, or
  // they squeeze the object away; from above, that push goes into the table.
  int in_the_way = 0;
  const double hand_back = tip_x - robot.hand_m - params.pregrasp_m;
  double beyond0 = y0, beyond1 = y1;
  for (const auto& p : p_G) {
    if (p.x() < tip_x - finger_l && p.x() >= hand_back &&
        std::abs(p.y() - mid_y) <= robot.hand_half_m.y() &&
        std::abs(p.z() - v_m) <= robot.hand_half_m.z()) {
      ++in_the_way;
    }
    if (p.x() > tip_x && p.x() <= tip_x + finger_l && std::abs(p.z() - v_m) <= finger_half_z) {
      beyond0 = std::min(beyond0, p.y());
      beyond1 = std::max(beyond1, p.y());
    }
  }
  const bool side = pitch_rad < M_PI / 2 - 1e-6;
  if (in_the_way > params.tolerated_points) {
    ++why->hand_collides;
    return std::nullopt;
  }
  if (side && (beyond1 - beyond0) > width + params.widening_tolerance_m) {
    ++why->short_of_widest;
    return std::nullopt;
  }
  GraspSite g;
  g.azimuth_rad = azimuth_rad;
  g.pitch_rad = pitch_rad;
  g.tip_W = centre_W + R_WG * Eigen::Vector3d(tip_x, mid_y, v_m);
  g.width_m = width;
  g.offset_m = (sum / contacts).norm();
  g.contacts = contacts;
  g.cost = params.width_weight_per_m * width + params.offset_weight_per_m * g.offset_m +
           params.side_cost_m * (1.0 - pitch_rad / (M_PI / 2));
  return g;
}

}  // namespace

std::optional<GraspSite> EvaluateGrasp(const std::vector<Eigen::Vector3d>& points_W,
                                       const Eigen::Vector3d& centre_W, double table_z_m,
                                       double azimuth_rad, double pitch_rad, double v_m,
                                       const robots::ShellyParams& robot, const GraspParams& params,
                                       bool any_width, GraspRejections* why) {
  const Eigen::Matrix3d R = GripperRotation(azimuth_rad, pitch_rad);
  return Evaluate(InGripperAxes(points_W, centre_W, R), centre_W, table_z_m, azimuth_rad, pitch_rad,
                  v_m, R, robot, params, any_width, why);
}

std::vector<GraspSite> SynthesizeGrasps(const std::vector<Eigen::Vector3d>& points_W,
                                        const Eigen::Vector3d& centre_W, double table_z_m,
                                        const robots::ShellyParams& robot,
                                        const GraspParams& params, bool any_width,
                                        GraspRejections* why) {
  std::vector<GraspSite> sites;
  if (points_W.empty()) return sites;
  for (int j = 0; j < params.pitches; ++j) {
    const double pitch = params.pitches == 1 ? M_PI / 2
                                             : M_PI / 2 - (M_PI / 2 - params.min_pitch_rad) * j /
                                                              (params.pitches - 1);
    for (int k = 0; k < params.directions; ++k) {
      const double azimuth = 2 * M_PI * k / params.directions;
      const Eigen::Matrix3d R = GripperRotation(azimuth, pitch);
      const std::vector<Eigen::Vector3d> p_G = InGripperAxes(points_W, centre_W, R);
      double v0 = std::numeric_limits<double>::infinity(), v1 = -v0;
      for (const auto& p : p_G) v0 = std::min(v0, p.z()), v1 = std::max(v1, p.z());
      // Slabs centred from the middle outward, so ties keep the one nearest the centre.
      std::vector<GraspSite> found;
      const int n = static_cast<int>(std::floor(std::max(-v0, v1) / params.slab_step_m));
      for (int i = 0; i <= 2 * n; ++i) {
        const double v = (i % 2 ? -1 : 1) * ((i + 1) / 2) * params.slab_step_m;
        if (v < v0 || v > v1) continue;
        auto g =
            Evaluate(p_G, centre_W, table_z_m, azimuth, pitch, v, R, robot, params, any_width, why);
        if (g) found.push_back(*g);
      }
      std::stable_sort(found.begin(), found.end(),
                       [](const GraspSite& a, const GraspSite& b) { return a.cost < b.cost; });
      // The cheapest that still holds from a heading robust_heading_rad either side (where
      // the base stops is not exact).
      for (const GraspSite& g : found) {
        GraspRejections ignored;
        bool robust = true;
        for (double d : {-params.robust_heading_rad, params.robust_heading_rad}) {
          robust = robust && ReevaluateGrasp(g, points_W, centre_W, table_z_m, azimuth + d, robot,
                                             params, any_width, &ignored);
        }
        if (robust) {
          sites.push_back(g);
          break;
        }
        ++why->fragile;
      }
    }
  }
  std::stable_sort(sites.begin(), sites.end(),
                   [](const GraspSite& a, const GraspSite& b) { return a.cost < b.cost; });
  return sites;
}

std::optional<GraspSite> ReevaluateGrasp(const GraspSite& site,
                                         const std::vector<Eigen::Vector3d>& points_W,
                                         const Eigen::Vector3d& centre_W, double table_z_m,
                                         double azimuth_rad, const robots::ShellyParams& robot,
                                         const GraspParams& params, bool any_width,
                                         GraspRejections* why) {
  const Eigen::Matrix3d R = GripperRotation(azimuth_rad, site.pitch_rad);
  const double v = (R.transpose() * (site.tip_W - centre_W)).z();
  return Evaluate(InGripperAxes(points_W, centre_W, R), centre_W, table_z_m, azimuth_rad,
                  site.pitch_rad, v, R, robot, params, any_width, why);
}

std::array<Eigen::Vector3d, 8> BoxCorners(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::array<Eigen::Vector3d, 8> out;
  for (int c = 0; c < 8; ++c) {
    out[c] =
        Eigen::Vector3d(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
  }
  return out;
}

std::vector<Eigen::Vector3d> BoxSurfacePoints(const Eigen::Vector3d& centre_W,
                                              const Eigen::Vector3d& size_m, double yaw_rad,
                                              double step_m) {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d half = 0.5 * size_m;
  std::array<int, 3> n;
  for (int i = 0; i < 3; ++i) n[i] = std::max(1, static_cast<int>(std::ceil(size_m[i] / step_m)));
  // Each face: the axis it is normal to, both signs, a grid over the other two.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    for (double sign : {-1.0, 1.0}) {
      for (int i = 0; i <= n[u]; ++i) {
        for (int j = 0; j <= n[w]; ++j) {
          Eigen::Vector3d p;
          p[axis] = sign * half[axis];
          p[u] = -half[u] + size_m[u] * i / n[u];
          p[w] = -half[w] + size_m[w] * j / n[w];
          out.push_back(centre_W + R * p);
        }
      }
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> VoxelDownsample(const std::vector<Eigen::Vector3d>& points,
                                             double voxel_m) {
  std::map<std::tuple<long, long, long>, bool> seen;
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : points) {
    const auto key = std::make_tuple(std::lround(std::floor(p.x() / voxel_m)),
                                     std::lround(std::floor(p.y() / voxel_m)),
                                     std::lround(std::floor(p.z() / voxel_m)));
    if (seen.emplace(key, true).second) out.push_back(p);
  }
  return out;
}

}  // namespace seekbench::planning
