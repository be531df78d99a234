#include "scenes/mesh.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace seekbench::scenes {
namespace {

void AddTriangleFacing(TriMesh* m, int a, int b, int c, const Eigen::Vector3f& outward) {
  const auto& v = m->vertices;
  const Eigen::Vector3f n = (v[b] - v[a]).cross(v[c] - v[a]);
  if (n.dot(outward) >= 0) {
    m->faces.emplace_back(a, b, c);
  } else {
    m->faces.emplace_back(a, c, b);
  }
}

void FlipIfInsideOut(TriMesh* m) {
  if (m->Volume() >= 0) return;
  for (auto& f : m->faces) std::swap(f[1], f[2]);
}

template <typename T>
void Put(std::string* out, const T& x) {
  char b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  out->append(b, sizeof(T));
}

}  // namespace

void TriMesh::Append(const TriMesh& part, const Eigen::Affine3f& X, const Eigen::Vector2f& uv0,
                     const Eigen::Vector2f& uv1) {
  const int base = static_cast<int>(vertices.size());
  // A mirroring transform would turn the part inside out; keep its faces outward.
  const bool mirrored = X.linear().determinant() < 0;
  for (std::size_t i = 0; i < part.vertices.size(); ++i) {
    vertices.push_back(X * part.vertices[i]);
    uv.push_back(uv0 + part.uv[i].cwiseProduct(uv1 - uv0));
  }
  for (const auto& f : part.faces) {
    faces.emplace_back(base + f[0], base + (mirrored ? f[2] : f[1]),
                       base + (mirrored ? f[1] : f[2]));
  }
}

void TriMesh::Scale(const Eigen::Vector3f& s) {
  for (auto& v : vertices) v = v.cwiseProduct(s);
  if (s.prod() < 0) {
    for (auto& f : faces) std::swap(f[1], f[2]);
  }
}

double TriMesh::Volume() const {
  double vol = 0;
  for (const auto& f : faces) {
    vol += vertices[f[0]].cast<double>().dot(
               vertices[f[1]].cast<double>().cross(vertices[f[2]].cast<double>())) /
           6.0;
  }
  return vol;
}

Eigen::AlignedBox3f TriMesh::Bounds() const {
  Eigen::AlignedBox3f b;
  for (const auto& v : vertices) b.extend(v);
  return b;
}

TriMesh BoxMesh(const Eigen::Vector3f& h) {
  TriMesh m;
  // Per face: the axis u runs along (and its sign) so a print reads upright from outside;
  // v runs up z on the side faces and along y on the top and bottom.
  struct Face {
    int axis, sign, u, u_sign, v;
  };
  const Face faces[6] = {{0, 1, 1, 1, 2},  {0, -1, 1, -1, 2}, {1, 1, 0, -1, 2},
                         {1, -1, 0, 1, 2}, {2, 1, 0, 1, 1},   {2, -1, 0, 1, 1}};
  for (const Face& f : faces) {
    const int base = static_cast<int>(m.vertices.size());
    for (int k = 0; k < 4; ++k) {
      const float su = (k == 1 || k == 2) ? 1.0f : -1.0f, sv = (k >= 2) ? 1.0f : -1.0f;
      Eigen::Vector3f p;
      p[f.axis] = f.sign * h[f.axis];
      p[f.u] = f.u_sign * su * h[f.u];
      p[f.v] = sv * h[f.v];
      m.vertices.push_back(p);
      m.uv.emplace_back(0.5f * (su + 1), 0.5f * (sv + 1));
    }
    Eigen::Vector3f n = Eigen::Vector3f::Zero();
    n[f.axis] = static_cast<float>(f.sign);
    AddTriangleFacing(&m, base, base + 1, base + 2, n);
    AddTriangleFacing(&m, base, base + 2, base + 3, n);
  }
  return m;
}

TriMesh RevolveMesh(const std::vector<Eigen::Vector2f>& profile, int segments) {
  TriMesh m;
  const int n = static_cast<int>(profile.size());
  std::vector<float> length(n, 0.0f);
  for (int i = 1; i < n; ++i) length[i] = length[i - 1] + (profile[i] - profile[i - 1]).norm();
  const float total = std::max(length.back(), 1e-6f);
  // One ring of segments + 1 vertices per profile point (the seam is duplicated for u).
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= segments; ++j) {
      const float a = 2.0f * static_cast<float>(M_PI) * j / segments;
      m.vertices.emplace_back(profile[i].x() * std::cos(a), profile[i].x() * std::sin(a),
                              profile[i].y());
      m.uv.emplace_back(static_cast<float>(j) / segments, length[i] / total);
    }
  }
  const auto at = [&](int i, int j) { return i * (segments + 1) + j; };
  for (int i = 0; i + 1 < n; ++i) {
    const bool a_on_axis = profile[i].x() < 1e-7f, b_on_axis = profile[i + 1].x() < 1e-7f;
    if (a_on_axis && b_on_axis) continue;
    for (int j = 0; j < segments; ++j) {
      if (!a_on_axis) m.faces.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      if (!b_on_axis) m.faces.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  }
  FlipIfInsideOut(&m);
  return m;
}

TriMesh ArcTubeMesh(float R, float r, float a0, float a1, int arc_segments, int ring_segments) {
  TriMesh m;
  const auto centre = [&](float a) { return Eigen::Vector3f(R * std::cos(a), 0, R * std::sin(a)); };
  for (int i = 0; i <= arc_segments; ++i) {
    const float a = a0 + (a1 - a0) * i / arc_segments;
    const Eigen::Vector3f radial(std::cos(a), 0, std::sin(a)), side(0, 1, 0);
    for (int j = 0; j <= ring_segments; ++j) {
      const float phi = 2.0f * static_cast<float>(M_PI) * j / ring_segments;
      m.vertices.push_back(centre(a) + r * (std::cos(phi) * radial + std::sin(phi) * side));
      m.uv.emplace_back(static_cast<float>(j) / ring_segments,
                        static_cast<float>(i) / arc_segments);
    }
  }
  const auto at = [&](int i, int j) { return i * (ring_segments + 1) + j; };
  for (int i = 0; i < arc_segments; ++i) {
    for (int j = 0; j < ring_segments; ++j) {
      m.faces.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.faces.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  // Caps: a fan at each end, facing away from the tube.
  for (int end = 0; end < 2; ++end) {
    const float a = end == 0 ? a0 : a1;
    const int ring = end == 0 ? 0 : arc_segments;
    const Eigen::Vector3f tangent =
        (end == 0 ? -1.0f : 1.0f) * Eigen::Vector3f(-std::sin(a), 0, std::cos(a));
    const int c = static_cast<int>(m.vertices.size());
    m.vertices.push_back(centre(a));
    m.uv.emplace_back(0.5f, end == 0 ? 0.0f : 1.0f);
    for (int j = 0; j < ring_segments; ++j)
      AddTriangleFacing(&m, c, at(ring, j), at(ring, j + 1), tangent);
  }
  FlipIfInsideOut(&m);
  return m;
}

std::string ToMsh(const TriMesh& mesh) {
  std::string out;
  const auto nv = static_cast<std::int32_t>(mesh.vertices.size());
  const auto nf = static_cast<std::int32_t>(mesh.faces.size());
  Put(&out, nv);
  Put(&out, std::int32_t{0});
  Put(&out, nv);
  Put(&out, nf);
  for (const auto& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) Put(&out, v[k]);
  }
  for (const auto& t : mesh.uv) {
    Put(&out, t.x());
    Put(&out, t.y());
  }
  for (const auto& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) Put(&out, static_cast<std::int32_t>(f[k]));
  }
  return out;
}

}  // namespace seekbench::scenes
