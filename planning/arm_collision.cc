#include "planning/arm_collision.h"

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "perception/inspect.h"
#include "perception/shape_completion.h"

namespace seekbench::planning {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

Geometry ShapeGeometry(const robots::RobotShape& s, double pad) {
  switch (s.kind) {
    case robots::RobotShape::Kind::kBox:
      return std::make_shared<fcl::Boxd>(2 * (s.half + Eigen::Vector3d::Constant(pad)));
    case robots::RobotShape::Kind::kCapsule:
      return std::make_shared<fcl::Capsuled>(s.half.x() + pad, 2 * s.half.z());
    case robots::RobotShape::Kind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(s.half.x() + pad, 2 * (s.half.z() + pad));
  }
  return nullptr;
}

// A shape that moves with a frame: its geometry (exact and padded) at X in that frame.
struct Part {
  std::string name;
  int link{0};  // 0..2: ArmLinkFrames; 3: the gripper frame (a held object)
  Eigen::Isometry3d X{Eigen::Isometry3d::Identity()};
  std::unique_ptr<fcl::CollisionObjectd> exact, padded;
  bool checks_body{true};  // against the robot's base, torso and laser housing
};

Part MakePart(const robots::RobotShape& s, int link, double pad) {
  Part p;
  p.name = s.name;
  p.link = link;
  p.X = s.X;
  p.exact = std::make_unique<fcl::CollisionObjectd>(ShapeGeometry(s, 0.0));
  p.padded = std::make_unique<fcl::CollisionObjectd>(ShapeGeometry(s, pad));
  return p;
}

struct Obstacle {
  std::string name;
  std::unique_ptr<fcl::CollisionObjectd> object;
};

std::unique_ptr<fcl::CollisionObjectd> PrismObject(const ArmObstacles::Prism& prism) {
  std::vector<Eigen::Vector2d> poly = prism.polygon_W;
  double area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  if (area < 0) std::reverse(poly.begin(), poly.end());  // counter-clockwise from above
  const int n = static_cast<int>(poly.size());
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>();
  for (const auto& p : poly) vertices->emplace_back(p.x(), p.y(), prism.top_z_m);
  for (const auto& p : poly) vertices->emplace_back(p.x(), p.y(), prism.bottom_z_m);
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);
  for (int i = 0; i < n; ++i) faces->push_back(i);
  faces->push_back(n);
  for (int i = n - 1; i >= 0; --i) faces->push_back(n + i);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, n + i, n + j, j});
  }
  auto convex = std::make_shared<fcl::Convexd>(vertices, n + 2, faces);
  return std::make_unique<fcl::CollisionObjectd>(convex);
}

bool Collide(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b) {
  if (!a->getAABB().overlap(b->getAABB())) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(a, b, request, result) > 0;
}

}  // namespace

struct ArmCollisionChecker::Impl {
  robots::ShellyParams robot;
  Eigen::Isometry3d X_WB;
  double pad{0.01};
  double gripper_m{0.0};
  std::vector<Part> parts;  // the arm's, and a held object last
  bool holding{false};
  bool arm_only{false};  // the hand and fingers not checked
  std::vector<Obstacle> body;       // in W, at the base pose
  std::vector<Eigen::Isometry3d> body_X_BS;  // each body shape in the base frame
  std::vector<Obstacle> obstacles;  // in W
  std::shared_ptr<octomap::OcTree> tree;
  mutable long long checks{0};

  void BuildArm() {
    parts.clear();
    const auto shapes = robots::ArmShapes(robot, gripper_m);
    for (int link = 0; link < 3; ++link) {
      for (const auto& s : shapes[link]) parts.push_back(MakePart(s, link, pad));
    }
  }

  // Places every part at `q`; the first colliding pair's names, or none.
  bool Check(const robots::ArmQ& q, bool padded, std::string* contact) const {
    ++checks;
    const auto links = robots::ArmLinkFrames(robot, q);
    const Eigen::Isometry3d X_BG = robots::ArmForwardKinematics(robot, q);
    for (const Part& p : parts) {
      if (arm_only && p.link == 2) continue;
      const Eigen::Isometry3d X_WP = X_WB * (p.link < 3 ? links[p.link] : X_BG) * p.X;
      // The exact shape always (the body's check), the padded one when asked.
      p.exact->setTransform(X_WP);
      p.exact->computeAABB();
      if (padded) {
        p.padded->setTransform(X_WP);
        p.padded->computeAABB();
      }
      fcl::CollisionObjectd* mine = padded ? p.padded.get() : p.exact.get();
      for (const Obstacle& o : obstacles) {
        if (Collide(mine, o.object.get())) {
          if (contact) *contact = p.name + " - " + o.name;
          return true;
        }
      }
      // The robot's own body, exactly: its shapes are known, and the folded arm rests close.
      if (!p.checks_body) continue;
      for (const Obstacle& o : body) {
        if (p.link == 0 && o.name != "base") continue;  // the shoulder sits on the torso
        // The elbow-up arm's links sweep the tilting laser's housing, which the simulator never
        // pairs with them; a held object it does.
        if (p.link < 3 && o.name == "tilt_laser") continue;
        if (Collide(p.exact.get(), o.object.get())) {
          if (contact) *contact = p.name + " - robot " + o.name;
          return true;
        }
      }
    }
    return false;
  }
};

ArmCollisionChecker::ArmCollisionChecker(const robots::ShellyParams& robot, const Pose2& base_W,
                                         const ArmObstacles& obstacles, double padding_m)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.robot = robot;
  m.X_WB = base_W.ToIsometry();
  m.pad = padding_m;
  m.BuildArm();
  // The body 5 mm inside its shapes: the simulator never pairs the robot with itself, and the
  // folded hand swung aside grazes the torso's front.
  for (const auto& s : robots::BodyShapes(robot)) {
    Obstacle o{s.name, std::make_unique<fcl::CollisionObjectd>(ShapeGeometry(s, -0.005))};
    o.object->setTransform(m.X_WB * s.X);
    o.object->computeAABB();
    m.body.push_back(std::move(o));
    m.body_X_BS.push_back(s.X);
  }
  for (const auto& b : obstacles.boxes) {
    Obstacle o{b.name, std::make_unique<fcl::CollisionObjectd>(
                           std::make_shared<fcl::Boxd>(2 * b.half), b.X_W)};
    o.object->computeAABB();
    m.obstacles.push_back(std::move(o));
  }
  for (const auto& p : obstacles.prisms) {
    if (p.polygon_W.size() < 3) continue;
    Obstacle o{p.name, PrismObject(p)};
    o.object->computeAABB();
    m.obstacles.push_back(std::move(o));
  }
  if (!obstacles.points_W.empty()) {
    m.tree = std::make_shared<octomap::OcTree>(obstacles.octree_resolution_m);
    for (const auto& p : obstacles.points_W) m.tree->updateNode(p.x(), p.y(), p.z(), true, true);
    m.tree->updateInnerOccupancy();
    Obstacle o{"depth", std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::OcTreed>(
                            std::shared_ptr<const octomap::OcTree>(m.tree)))};
    o.object->computeAABB();
    m.obstacles.push_back(std::move(o));
  }
}

ArmCollisionChecker::~ArmCollisionChecker() = default;

void ArmCollisionChecker::SetGripper(double gripper_m) {
  Impl& m = *impl_;
  if (gripper_m == m.gripper_m) return;
  m.gripper_m = gripper_m;
  std::optional<Part> held;
  if (m.holding) held = std::move(m.parts.back());
  m.BuildArm();
  if (held) m.parts.push_back(std::move(*held));
}

void ArmCollisionChecker::AttachBox(const Eigen::Isometry3d& X_GO, const Eigen::Vector3d& half) {
  DetachBox();
  robots::RobotShape s;
  s.X = X_GO;
  s.half = half;
  s.name = "held object";
  impl_->parts.push_back(MakePart(s, 3, impl_->pad));
  impl_->holding = true;
}

void ArmCollisionChecker::DetachBox() {
  if (!impl_->holding) return;
  impl_->parts.pop_back();
  impl_->holding = false;
}

void ArmCollisionChecker::SetArmOnly(bool arm_only) { impl_->arm_only = arm_only; }

void ArmCollisionChecker::SetBase(const Pose2& base_W) {
  Impl& m = *impl_;
  m.X_WB = base_W.ToIsometry();
  for (std::size_t i = 0; i < m.body.size(); ++i) {
    m.body[i].object->setTransform(m.X_WB * m.body_X_BS[i]);
    m.body[i].object->computeAABB();
  }
}

bool ArmCollisionChecker::Free(const robots::ArmQ& q, bool padded) const {
  return !impl_->Check(q, padded, nullptr);
}

std::string ArmCollisionChecker::Contact(const robots::ArmQ& q, bool padded) const {
  std::string contact;
  impl_->Check(q, padded, &contact);
  return contact;
}

bool ArmCollisionChecker::SegmentFree(const robots::ArmQ& a, const robots::ArmQ& b, double step_rad,
                                      bool padded) const {
  double largest = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(b[i] - a[i]));
  const int n = std::max(1, static_cast<int>(std::ceil(largest / step_rad)));
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    robots::ArmQ q(a.size());
    for (Eigen::Index i = 0; i < a.size(); ++i) q[i] = a[i] + s * (b[i] - a[i]);
    if (!Free(q, padded)) return false;
  }
  return true;
}

const robots::ShellyParams& ArmCollisionChecker::robot() const { return impl_->robot; }

long long ArmCollisionChecker::checks() const { return impl_->checks; }

int ArmCollisionChecker::octree_leaves() const {
  if (!impl_->tree) return 0;
  int n = 0;
  for (auto it = impl_->tree->begin_leafs(); it != impl_->tree->end_leafs(); ++it) {
    n += impl_->tree->isNodeOccupied(*it);
  }
  return n;
}

bool PathFree(const ArmCollisionChecker& checker, const std::vector<robots::ArmQ>& path,
              double step_rad, std::string* contact) {
  for (std::size_t k = 1; k < path.size(); ++k) {
    if (!checker.SegmentFree(path[k - 1], path[k], step_rad, false)) {
      if (contact) {
        *contact = checker.Contact(checker.Free(path[k], false) ? path[k - 1] : path[k], false);
      }
      return false;
    }
  }
  return true;
}

int DropOwnPoints(ArmObstacles* obstacles, const robots::ShellyParams& robot, const Pose2& base_W,
                  const robots::ArmQ& q, double gripper_m, double margin_m) {
  // Every shape placed in B.
  std::vector<robots::RobotShape> shapes = robots::BodyShapes(robot);
  const auto links = robots::ArmLinkFrames(robot, q);
  const auto arm = robots::ArmShapes(robot, gripper_m);
  for (int link = 0; link < 3; ++link) {
    for (robots::RobotShape s : arm[link]) {
      s.X = links[link] * s.X;
      shapes.push_back(s);
    }
  }
  const Eigen::Isometry3d X_BW = base_W.ToIsometry().inverse();
  // Nothing of the robot is farther from its base's axis than the arm's length and the hand.
  const double reach = std::max(robot.base_radius_m, robot.arm_mount_B.head<2>().norm() +
                                                         robot.upper_arm_m + robot.forearm_m +
                                                         robot.hand_m) +
                       margin_m;
  const auto before = obstacles->points_W.size();
  std::erase_if(obstacles->points_W, [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector3d p_B = X_BW * p_W;
    if (p_B.head<2>().norm() > reach) return false;
    return std::any_of(shapes.begin(), shapes.end(), [&](const robots::RobotShape& s) {
      return robots::ShapeContains(s, p_B, margin_m);
    });
  });
  return static_cast<int>(before - obstacles->points_W.size());
}

ArmObstacles ObstaclesFromView(const perception::SegmentedView& view, int target,
                               const ArmSceneParams& params, const perception::TableRegion* region,
                               const Eigen::Vector3d* camera_W, Rng* rng) {
  ArmObstacles out;
  out.octree_resolution_m = params.octree_resolution_m;
  const auto& seg = view.segmentation;
  const double plane = seg.plane_height_m;
  if (seg.plane_found && seg.hull_W.size() >= 3) {
    out.prisms.push_back({seg.hull_W, plane - params.table_thickness_m, plane, "table"});
  }
  if (seg.plane_found && region) {
    const Eigen::Rotation2Dd R(region->yaw_rad);
    std::vector<Eigen::Vector2d> corners;
    for (const auto& [u, v] :
         {std::pair{1, 1}, std::pair{-1, 1}, std::pair{-1, -1}, std::pair{1, -1}}) {
      corners.push_back(region->center_W +
                        R * Eigen::Vector2d(0.5 * u * region->length_m, 0.5 * v * region->width_m));
    }
    out.prisms.push_back({corners, plane - params.table_thickness_m, plane, "table (map)"});
  }
  // Boxes of the objects: the neighbours' grown (obstacles), the target's grown by its margin
  // (its points, left out of the octree).
  auto box_of = [&](const perception::ObjectCandidate& o, double margin) {
    ArmObstacles::Box b;
    const double h = o.extent_m.z();
    b.X_W = Eigen::Translation3d(o.centroid_W.x(), o.centroid_W.y(), plane + 0.5 * h) *
            Eigen::AngleAxisd(o.yaw_rad, Eigen::Vector3d::UnitZ());
    b.half = 0.5 * o.extent_m + Eigen::Vector3d::Constant(margin);
    return b;
  };
  std::vector<ArmObstacles::Box> excluded;
  for (int i = 0; i < static_cast<int>(seg.objects.size()); ++i) {
    if (i == target) {
      excluded.push_back(box_of(seg.objects[i], params.target_margin_m));
      continue;
    }
    ArmObstacles::Box b = box_of(seg.objects[i], params.neighbour_margin_m);
    b.name = "object " + std::to_string(i);
    excluded.push_back(b);
    out.boxes.push_back(std::move(b));
  }
  auto inside_hull = [&](const Eigen::Vector2d& p) {
    const auto& h = seg.hull_W;
    if (h.size() < 3) return false;
    int sign = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
      const Eigen::Vector2d e = h[(i + 1) % h.size()] - h[i], d = p - h[i];
      const double c = e.x() * d.y() - e.y() * d.x();
      const int s = c > 0 ? 1 : (c < 0 ? -1 : 0);
      if (s != 0 && sign != 0 && s != sign) return false;
      if (s != 0) sign = s;
    }
    return true;
  };
  for (const auto& pf : view.cloud.points) {
    const Eigen::Vector3d p = pf.cast<double>();
    if (!p.allFinite() || p.z() < params.min_point_z_m) continue;
    if (seg.plane_found && p.z() < plane + params.plane_band_m &&
        p.z() > plane - params.table_thickness_m - params.plane_band_m &&
        inside_hull(p.head<2>())) {
      continue;
    }
    bool in_box = false;
    for (const auto& b : excluded) {
      const Eigen::Vector3d l = b.X_W.inverse() * p;
      if ((l.cwiseAbs() - b.half).maxCoeff() <= 0) {
        in_box = true;
        break;
      }
    }
    if (!in_box) out.points_W.push_back(p);
  }
  if (!camera_W || !rng || target < 0 || !seg.plane_found) return out;
  const Eigen::Vector2d at = seg.objects[target].centroid_W.head<2>();
  for (int i = 0; i < static_cast<int>(seg.objects.size()); ++i) {
    const auto& o = seg.objects[i];
    if (i == target || (o.centroid_W.head<2>() - at).norm() > params.complete_within_m) continue;
    std::vector<Eigen::Vector3d> points;
    for (int k : o.point_indices) points.push_back(view.cloud.points[k].cast<double>());
    const auto shapes = perception::CompleteShape(points, plane, *camera_W,
                                                  perception::ShapeCompletionParams{}, rng);
    if (!shapes.empty()) {
      out.points_W.insert(out.points_W.end(), shapes.front().points_W.begin(),
                          shapes.front().points_W.end());
    }
  }
  return out;
}

}  // namespace seekbench::planning
