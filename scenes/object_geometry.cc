#include "scenes/object_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seekbench::scenes {
namespace {

constexpr int kSegments = 24;

using Vec2 = Eigen::Vector2f;

// Unit profiles (radius, z) in [0, 1].
std::vector<Vec2> CylinderProfile() { return {{0, 0}, {1, 0}, {1, 1}, {0, 1}}; }

std::vector<Vec2> SphereProfile() {
  std::vector<Vec2> p;
  const int n = 12;
  for (int i = 0; i <= n; ++i) {
    const float a = static_cast<float>(M_PI) * i / n;
    p.emplace_back(std::sin(a), 0.5f * (1 - std::cos(a)));
  }
  p.front().x() = p.back().x() = 0;
  return p;
}

// A capsule whose hemispherical caps take `cap` of the unit length at each end.
std::vector<Vec2> CapsuleProfile(float cap) {
  std::vector<Vec2> p;
  const int n = 6;
  for (int i = 0; i <= n; ++i) {
    const float a = 0.5f * static_cast<float>(M_PI) * i / n;
    p.emplace_back(std::sin(a), cap * (1 - std::cos(a)));
  }
  for (int i = 0; i <= n; ++i) {
    const float a = 0.5f * static_cast<float>(M_PI) * i / n;
    p.emplace_back(std::cos(a), 1 - cap + cap * std::sin(a));
  }
  p.front().x() = p.back().x() = 0;
  return p;
}

// The rotation taking local z to the part's axis.
Eigen::Matrix3f AxisRotation(char axis) {
  if (axis == 'x')
    return Eigen::AngleAxisf(0.5f * static_cast<float>(M_PI), Eigen::Vector3f::UnitY())
        .toRotationMatrix();
  if (axis == 'y')
    return Eigen::AngleAxisf(-0.5f * static_cast<float>(M_PI), Eigen::Vector3f::UnitX())
        .toRotationMatrix();
  return Eigen::Matrix3f::Identity();
}

int AxisIndex(char axis) { return axis == 'x' ? 0 : axis == 'y' ? 1 : 2; }

// Outer radius of a profile at height z (the largest radius of any edge crossing z).
float RadiusAt(const std::vector<Vec2>& p, float z) {
  float r = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Vec2 a = p[i], b = p[i + 1];
    if (z < std::min(a.y(), b.y()) || z > std::max(a.y(), b.y())) continue;
    if (std::abs(b.y() - a.y()) < 1e-6f) {
      r = std::max({r, a.x(), b.x()});
    } else {
      r = std::max(r, a.x() + (z - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
  }
  return r;
}

struct Band {
  float z0, z1, r;
};

// Up to three bands of nearly constant radius along a profile.
std::vector<Band> Bands(const std::vector<Vec2>& profile) {
  const int n = 16;
  std::vector<Band> bands;
  for (int i = 0; i < n; ++i) {
    const float z0 = static_cast<float>(i) / n, z1 = static_cast<float>(i + 1) / n;
    const float r = RadiusAt(profile, 0.5f * (z0 + z1));
    if (!bands.empty() && std::abs(bands.back().r - r) < 0.15f) {
      Band& b = bands.back();
      b.r = (b.r * (b.z1 - b.z0) + r * (z1 - z0)) / (z1 - b.z0);
      b.z1 = z1;
    } else {
      bands.push_back({z0, z1, r});
    }
  }
  while (bands.size() > 3) {
    std::size_t best = 0;
    for (std::size_t i = 1; i + 1 < bands.size(); ++i) {
      if (std::abs(bands[i].r - bands[i + 1].r) < std::abs(bands[best].r - bands[best + 1].r))
        best = i;
    }
    Band& a = bands[best];
    const Band& b = bands[best + 1];
    a.r = (a.r * (a.z1 - a.z0) + b.r * (b.z1 - b.z0)) / (b.z1 - a.z0);
    a.z1 = b.z1;
    bands.erase(bands.begin() + static_cast<long>(best) + 1);
  }
  // Drop slivers the gripper could not tell from nothing.
  bands.erase(std::remove_if(bands.begin(), bands.end(), [](const Band& b) { return b.r < 0.05f; }),
              bands.end());
  return bands;
}

void AddBox(std::vector<CollisionPrimitive>* out, const Eigen::Vector3d& pos,
            const Eigen::Vector3d& half,
            const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  out->push_back({"box", pos, q, half});
}

// Three boxes of half extents `half`, 30 degrees apart about z: a twelve-pointed star whose
// corners reach sqrt(2) of half's x and y. A flat finger closing from any heading meets a corner
// within 15 degrees of its diagonal, between 1.366 and 1.414 of half (a box's support varies
// from 1 to 1.414), so the star grips like a round part. The first box rests on what is below;
// the others stop 2 mm above it, so the part stands on four contacts.
constexpr double kStarSupport = 0.94 / 1.366;  // half extents for a support of 0.94 radii
void AddStar(std::vector<CollisionPrimitive>* out, const Eigen::Vector3d& pos,
             const Eigen::Vector3d& half) {
  AddBox(out, pos, half);
  const double lift = std::min(0.002, half.z());
  for (double yaw : {M_PI / 6, -M_PI / 6}) {
    AddBox(out, pos + Eigen::Vector3d(0, 0, 0.5 * lift), half - Eigen::Vector3d(0, 0, 0.5 * lift),
           Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
  }
}

// A round part's collision, per band of its profile and its full height, so it rests on a flat
// face at the height of its visual: upright, a star (AddStar) that a finger meets between 0.94
// and 0.97 of the band's radius; lying, a box of 0.85 of the radius across (its corners reach
// 1.2 radii, so a gripper closing across the part meets it within 15% of the visual surface).
void AddRoundCollision(std::vector<CollisionPrimitive>* out, const std::vector<Vec2>& profile,
                       char axis, const Eigen::Vector3d& c, const Eigen::Vector3d& E) {
  const int a = AxisIndex(axis), u = (a + 1) % 3, v = (a + 2) % 3;
  for (const Band& b : Bands(profile)) {
    Eigen::Vector3d pos = c, half;
    pos[a] += (0.5 * (b.z0 + b.z1) - 0.5) * E[a];
    half[a] = 0.5 * (b.z1 - b.z0) * E[a];
    if (a == 2) {
      const double k = kStarSupport * b.r * 0.5;
      AddStar(out, pos, Eigen::Vector3d(k * E[u], k * E[v], half[a]));
      continue;
    }
    half[u] = 0.85 * b.r * 0.5 * E[u];
    half[v] = 0.85 * b.r * 0.5 * E[v];
    // A lying part keeps its full height, so it rests where its surface touches the table.
    if (u == 2) half[u] = b.r * 0.5 * E[u];
    if (v == 2) half[v] = b.r * 0.5 * E[v];
    AddBox(out, pos, half);
  }
}

void AddCapsule(std::vector<CollisionPrimitive>* out, const Eigen::Vector3d& p0,
                const Eigen::Vector3d& p1, double r) {
  const Eigen::Vector3d d = p1 - p0;
  out->push_back({"capsule", 0.5 * (p0 + p1),
                  Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d.normalized()),
                  Eigen::Vector3d(r, 0.5 * d.norm(), 0)});
}

}  // namespace

ObjectGeometry BuildObjectGeometry(const CategoryModel& model, const ObjectInstance& o) {
  if (o.category != model.name) {
    throw std::invalid_argument("object '" + o.name + "' is a " + o.category + ", not a " +
                                model.name);
  }
  ObjectGeometry g;
  const Eigen::Vector3d S = o.size_m;
  for (const PartModel& part : model.parts) {
    const Eigen::Vector3d c(part.at.x() * S.x(), part.at.y() * S.y(), (part.at.z() - 0.5) * S.z());
    const Eigen::Vector3d E = part.extent.cwiseProduct(S);
    Eigen::Vector2f uv0, uv1;
    PaintRect(part.paint, &uv0, &uv1);
    const int a = AxisIndex(part.axis), u = (a + 1) % 3, v = (a + 2) % 3;
    if (part.shape == "box") {
      g.visual.Append(BoxMesh((0.5 * E).cast<float>()),
                      Eigen::Affine3f(Eigen::Translation3f(c.cast<float>())), uv0, uv1);
      if (part.collide) AddBox(&g.collision, c, 0.5 * E);
    } else if (part.shape == "handle") {
      const double r = 0.5 * E.y(), Rz = std::max(0.5 * E.z() - r, 1e-3);
      const double kx = E.x() / (Rz + r);  // the bow's outer edge at the part's far side
      const Eigen::Vector3d base(c.x() - 0.5 * E.x(), c.y(), c.z());
      Eigen::Affine3f X = Eigen::Translation3f(base.cast<float>()) *
                          Eigen::Scaling(static_cast<float>(kx), 1.0f, 1.0f);
      g.visual.Append(ArcTubeMesh(static_cast<float>(Rz), static_cast<float>(r), -0.5f * M_PI,
                                  0.5f * M_PI, 12, 8),
                      X, uv0, uv1);
      if (part.collide) {
        const double angles[4] = {-0.5 * M_PI, -M_PI / 6, M_PI / 6, 0.5 * M_PI};
        for (int i = 0; i < 3; ++i) {
          const auto at = [&](double t) {
            return Eigen::Vector3d(base.x() + kx * Rz * std::cos(t), base.y(),
                                   base.z() + Rz * std::sin(t));
          };
          AddCapsule(&g.collision, at(angles[i]), at(angles[i + 1]), r);
        }
      }
    } else {
      // Round shapes: a unit surface of revolution about z, turned to the axis and scaled.
      std::vector<Vec2> profile;
      if (part.shape == "revolve") {
        profile = part.profile;
      } else if (part.shape == "cylinder") {
        profile = CylinderProfile();
      } else if (part.shape == "sphere") {
        profile = SphereProfile();
      } else {  // capsule
        const double cap = std::min(0.5, 0.5 * std::min(E[u], E[v]) / E[a]);
        profile = CapsuleProfile(static_cast<float>(cap));
      }
      TriMesh unit = RevolveMesh(profile, kSegments);
      for (auto& p : unit.vertices) p = Eigen::Vector3f(0.5f * p.x(), 0.5f * p.y(), p.z() - 0.5f);
      Eigen::Vector3f Elocal;  // the part's extents in its local frame (z along the axis)
      Elocal << static_cast<float>(E[u]), static_cast<float>(E[v]), static_cast<float>(E[a]);
      if (part.axis == 'x')
        Elocal << static_cast<float>(E.z()), static_cast<float>(E.y()), static_cast<float>(E.x());
      if (part.axis == 'y')
        Elocal << static_cast<float>(E.x()), static_cast<float>(E.z()), static_cast<float>(E.y());
      Eigen::Affine3f X = Eigen::Translation3f(c.cast<float>()) *
                          Eigen::Affine3f(AxisRotation(part.axis)) * Eigen::Scaling(Elocal);
      g.visual.Append(unit, X, uv0, uv1);
      if (!part.collide) continue;
      if (part.shape == "sphere") {
        // A star of its full height (it rests on its lowest point, and rolls away from no
        // finger) that a finger meets between 0.94 and 0.97 of the radius.
        AddStar(
            &g.collision, c,
            Eigen::Vector3d(kStarSupport * 0.5 * E.x(), kStarSupport * 0.5 * E.y(), 0.5 * E.z()));
      } else if (part.shape == "capsule") {
        const double r = 0.5 * std::min(E[u], E[v]);
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[a] = std::max(0.5 * E[a] - r, 1e-4);
        AddCapsule(&g.collision, c - d, c + d, r);
      } else {
        AddRoundCollision(&g.collision, profile, part.axis, c, E);
      }
    }
  }
  TextureSpec t;
  t.pattern = o.pattern;
  t.body_rgb = o.rgb;
  t.accent_rgb = o.accent_rgb;
  t.label = model.label;
  t.seed = o.texture_seed;
  g.texture_rgb = DrawTexture(t);
  return g;
}

}  // namespace seekbench::scenes
