// Shape completion (shape_completion.h) on synthetic views with a known answer: the visible half
// of a cylinder and of a box, as a depth camera above the table sees them, with 1 mm noise.

#include "perception/shape_completion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace seekbench::perception {
namespace {

constexpr double kTable = 0.75;
const Eigen::Vector3d kCamera(1.0, 0.1, 1.35);

struct Sample {
  Eigen::Vector3d p, n;  // a surface point and its outward normal
};

// What the camera sees of a convex shape: the samples facing it, with noise along the ray.
std::vector<Eigen::Vector3d> View(const std::vector<Sample>& surface, Rng* rng) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& s : surface) {
    const Eigen::Vector3d to_camera = kCamera - s.p;
    if (s.n.dot(to_camera) <= 0.05 * to_camera.norm()) continue;
    out.push_back(s.p - rng->Normal(0.0, 0.001) * to_camera.normalized());
  }
  return out;
}

// A frustum (a cup's shape) of radius r0 at the table and r1 at the top, height h, standing on
// the table at (x, y); r0 == r1 is a cylinder.
std::vector<Sample> Frustum(double x, double y, double r0, double r1, double h) {
  std::vector<Sample> out;
  const double slope = (r1 - r0) / h;
  for (double z = 0.001; z < h; z += 0.002) {
    const double r = r0 + slope * z;
    for (int k = 0; k < 180; ++k) {
      const double t = 2 * M_PI * k / 180;
      const Eigen::Vector3d radial(std::cos(t), std::sin(t), 0);
      out.push_back({Eigen::Vector3d(x, y, kTable + z) + r * radial,
                     (radial - slope * Eigen::Vector3d::UnitZ()).normalized()});
    }
  }
  for (double u = -r1; u <= r1; u += 0.002) {
    for (double v = -r1; v <= r1; v += 0.002) {
      if (u * u + v * v < r1 * r1) {
        out.push_back({Eigen::Vector3d(x + u, y + v, kTable + h), Eigen::Vector3d::UnitZ()});
      }
    }
  }
  return out;
}

// The distance from `p` to the surface of that frustum (near enough for a slight taper).
double FrustumDistance(const Eigen::Vector3d& p, double x, double y, double r0, double r1,
                       double h) {
  const double z = std::clamp(p.z() - kTable, 0.0, h);
  const double dr = (std::hypot(p.x() - x, p.y() - y) - (r0 + (r1 - r0) * z / h)) /
                    std::sqrt(1 + std::pow((r1 - r0) / h, 2));
  const double dz = std::abs(p.z() - kTable - 0.5 * h) - 0.5 * h;
  const double outside = std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
  return outside > 0 ? outside : -std::max(dr, dz);
}

// A box of half-extents (a, b, c) yawed by `yaw`, standing on the table at (x, y).
std::vector<Sample> Box(double x, double y, double yaw, const Eigen::Vector3d& half) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d centre(x, y, kTable + half.z());
  std::vector<Sample> out;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (double s = -half[u]; s <= half[u]; s += 0.002) {
        for (double t = -half[v]; t <= half[v]; t += 0.002) {
          Eigen::Vector3d p_B = Eigen::Vector3d::Zero();
          p_B[axis] = side * half[axis];
          p_B[u] = s;
          p_B[v] = t;
          Eigen::Vector3d n_B = Eigen::Vector3d::Zero();
          n_B[axis] = side;
          out.push_back({centre + R * p_B, R * n_B});
        }
      }
    }
  }
  return out;
}

double BoxDistance(const Eigen::Vector3d& p, double x, double y, double yaw,
                   const Eigen::Vector3d& half) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d q =
      (R.transpose() * (p - Eigen::Vector3d(x, y, kTable + half.z()))).cwiseAbs() - half;
  const double outside = q.cwiseMax(0.0).norm();
  return outside > 0 ? outside : -q.maxCoeff();
}

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The median distance from a completed shape's points to the true surface.
double MedianError(const CompletedShape& s,
                   const std::function<double(const Eigen::Vector3d&)>& d) {
  std::vector<double> e;
  for (const auto& p : s.points_W) e.push_back(d(p));
  return Median(e);
}

const CompletedShape* Method(const std::vector<CompletedShape>& shapes, CompletionMethod m) {
  for (const auto& s : shapes)
    if (s.method == m) return &s;
  return nullptr;
}

TEST(ShapeCompletionTest, ACylinderIsCompletedByEveryMethodAndItsAxisFound) {
  Rng noise(1);
  const double x = 0.2, y = 0.1, r = 0.04, h = 0.12;
  const auto view = View(Frustum(x, y, r, r, h), &noise);
  Rng rng(7);
  const auto shapes = CompleteShape(view, kTable, kCamera, ShapeCompletionParams{}, &rng);
  ASSERT_EQ(shapes.size(), 4u);
  const auto truth = [&](const Eigen::Vector3d& p) { return FrustumDistance(p, x, y, r, r, h); };
  // A cylinder is a superquadric and a rotational extrusion alike: each method gets it right.
  for (const auto& s : shapes) {
    EXPECT_LT(MedianError(s, truth), 0.002) << CompletionMethodName(s.method);
    EXPECT_LT(s.residual_m, 0.002) << CompletionMethodName(s.method);
  }
  const CompletedShape* rot = Method(shapes, CompletionMethod::kRotational);
  ASSERT_TRUE(rot && rot->rotational);
  EXPECT_LT((rot->rotational->axis_point_W.head<2>() - Eigen::Vector2d(x, y)).norm(), 0.003);
  EXPECT_GT(rot->rotational->axis_W.z(), 0.99);
  EXPECT_NEAR(Median(rot->rotational->radius_m), r, 0.002);
  EXPECT_NEAR(rot->rotational->height_m, h, 0.003);
  // The back half, which the camera never saw, is there.
  const CompletedShape& best = shapes.front();
  int behind = 0;
  for (const auto& p : best.points_W) behind += p.x() < x - 0.5 * r;
  EXPECT_GT(behind, static_cast<int>(best.points_W.size()) / 8);
}

TEST(ShapeCompletionTest, ATaperedCupIsARotationalExtrusion) {
  // No superquadric tapers; the revolved profile does.
  Rng noise(4);
  const double x = 0.25, y = 0.05, r0 = 0.03, r1 = 0.045, h = 0.10;
  const auto view = View(Frustum(x, y, r0, r1, h), &noise);
  Rng rng(7);
  const auto shapes = CompleteShape(view, kTable, kCamera, ShapeCompletionParams{}, &rng);
  ASSERT_FALSE(shapes.empty());
  const CompletedShape& best = shapes.front();
  EXPECT_EQ(best.method, CompletionMethod::kRotational) << CompletionMethodName(best.method);
  ASSERT_TRUE(best.rotational.has_value());
  EXPECT_NEAR(best.rotational->radius_m.front(), r0, 0.004);
  EXPECT_NEAR(best.rotational->radius_m.back(), r1, 0.004);
  EXPECT_LT(MedianError(best, [&](const auto& p) { return FrustumDistance(p, x, y, r0, r1, h); }),
            0.002);
}

TEST(ShapeCompletionTest, ABoxIsASuperquadricOfItsExtents) {
  Rng noise(2);
  const double x = 0.15, y = 0.05, yaw = 0.4;
  const Eigen::Vector3d half(0.05, 0.03, 0.075);
  const auto view = View(Box(x, y, yaw, half), &noise);
  Rng rng(7);
  const auto shapes = CompleteShape(view, kTable, kCamera, ShapeCompletionParams{}, &rng);
  ASSERT_FALSE(shapes.empty());
  const CompletedShape& best = shapes.front();
  EXPECT_NE(best.method, CompletionMethod::kRotational);
  ASSERT_TRUE(best.superquadric.has_value());
  Eigen::Vector3d scale = best.superquadric->scale_m;
  if (scale.x() < scale.y()) std::swap(scale.x(), scale.y());
  EXPECT_NEAR(scale.x(), half.x(), 0.01);
  EXPECT_NEAR(scale.y(), half.y(), 0.01);
  EXPECT_NEAR(scale.z(), half.z(), 0.01);
  EXPECT_LT(MedianError(best, [&](const auto& p) { return BoxDistance(p, x, y, yaw, half); }),
            0.005);
}

TEST(ShapeCompletionTest, AThinBoardSeenFaceOnStaysThin) {
  // Its front and its narrow top are all the camera sees of it.
  Rng noise(5);
  const double x = 0.15, y = 0.1;
  const Eigen::Vector3d half(0.01, 0.10, 0.08);  // thin along the view
  const auto view = View(Box(x, y, 0.0, half), &noise);
  Rng rng(7);
  const auto shapes = CompleteShape(view, kTable, kCamera, ShapeCompletionParams{}, &rng);
  ASSERT_FALSE(shapes.empty());
  const CompletedShape& best = shapes.front();
  EXPECT_LT(MedianError(best, [&](const auto& p) { return BoxDistance(p, x, y, 0.0, half); }),
            0.005)
      << CompletionMethodName(best.method);
}

TEST(ShapeCompletionTest, SameViewSameShapeAndTooFewPointsGiveNone) {
  Rng noise(3);
  const auto view = View(Frustum(0.2, 0.1, 0.03, 0.03, 0.1), &noise);
  Rng a(5), b(5);
  const auto one = CompleteShape(view, kTable, kCamera, ShapeCompletionParams{}, &a);
  const auto two = CompleteShape(view, kTable, kCamera, ShapeCompletionParams{}, &b);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].method, two[i].method);
    EXPECT_EQ(one[i].residual_m, two[i].residual_m);
    EXPECT_EQ(one[i].points_W, two[i].points_W);
  }
  const std::vector<Eigen::Vector3d> few(view.begin(), view.begin() + 5);
  EXPECT_TRUE(CompleteShape(few, kTable, kCamera, ShapeCompletionParams{}, &a).empty());
}

TEST(ShapeCompletionTest, ASuperquadricsSurfaceIsWhereItsFunctionIsOne) {
  Superquadric q;
  q.scale_m = Eigen::Vector3d(0.05, 0.03, 0.08);
  q.e1 = 0.3;
  q.e2 = 0.6;
  q.X_WS.translate(Eigen::Vector3d(0.1, 0.2, 0.8));
  q.X_WS.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  for (const auto& p : q.SurfacePoints(12)) EXPECT_NEAR(q.InsideOutside(p), 1.0, 1e-6);
  EXPECT_LT(q.InsideOutside(q.X_WS.translation()), 1.0);
  EXPECT_GT(q.InsideOutside(q.X_WS.translation() + Eigen::Vector3d(0, 0, 0.1)), 1.0);
}

}  // namespace
}  // namespace seekbench::perception
