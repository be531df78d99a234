#pragma once
/// Triangle meshes generated in code for the object catalog: boxes, surfaces of revolution
/// (cups, bottles, bowls, cans; hollow ones with an inner wall) and swept tubes (mug
/// handles), each with texture coordinates, merged per object and written in MuJoCo's binary
/// .msh format. Meshes are closed and wound counter-clockwise seen from outside, so MuJoCo
/// computes a positive volume.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace seekbench::scenes {

struct TriMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector2f> uv;  // one per vertex, in [0,1]^2
  std::vector<Eigen::Vector3i> faces;

  /// Appends `part` transformed by X (rotation, per-axis scale, translation), with its texture
  /// coordinates mapped into the atlas rectangle [uv0, uv1].
  void Append(const TriMesh& part, const Eigen::Affine3f& X, const Eigen::Vector2f& uv0,
              const Eigen::Vector2f& uv1);
  /// Scales vertices per axis (a non-uniform scale keeps the winding).
  void Scale(const Eigen::Vector3f& s);
  /// Signed volume (positive for closed, outward-wound meshes).
  double Volume() const;
  Eigen::AlignedBox3f Bounds() const;
};

/// An axis-aligned box centred at the origin; each face carries the whole [0,1]^2.
TriMesh BoxMesh(const Eigen::Vector3f& half_extents);

/// Revolves a profile of (radius, z) points about z. The profile starts and ends on the axis
/// (radius 0) and runs counter-clockwise in the (r, z) half-plane, i.e. up the outside of
/// the solid (and, for hollow shapes, back down the inside). u runs around, v along the
/// profile's length.
TriMesh RevolveMesh(const std::vector<Eigen::Vector2f>& profile, int segments);

/// A tube of radius r swept along a circular arc of radius R in the xz-plane, centred at the
/// origin, from angle a0 to a1 (radians, measured from +x towards +z), with capped ends.
TriMesh ArcTubeMesh(float R, float r, float a0, float a1, int arc_segments, int ring_segments);

/// MuJoCo's binary mesh format: int32 nvertex, nnormal (0), ntexcoord, nface; float
/// vertices, float texcoords; int32 faces.
std::string ToMsh(const TriMesh& mesh);

}  // namespace seekbench::scenes
