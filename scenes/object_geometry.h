#pragma once
/// Turns a catalog model and a sampled instance into what the simulator needs: one textured
/// visual mesh, one procedural texture, and collision primitives a parallel gripper can close
/// on. Collision uses primitives rather than the mesh because MuJoCo collides meshes as their
/// convex hulls (a mug's hull has no handle) and because boxes rest on a table with four
/// contacts where a hull or cylinder gets one: round parts become a box per band of their
/// profile, handles a chain of capsules.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "scenes/catalog.h"
#include "scenes/mesh.h"

namespace seekbench::scenes {

/// A MuJoCo geom in the object's body frame (origin at the bounding-box centre).
struct CollisionPrimitive {
  std::string type;  // box, sphere or capsule
  Eigen::Vector3d pos{0, 0, 0};
  Eigen::Quaterniond quat{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d size{0, 0,
                       0};  // MuJoCo's: box half extents; sphere radius; capsule r, half-length
};

struct ObjectGeometry {
  TriMesh visual;  // body frame, texture coordinates into the atlas
  std::vector<CollisionPrimitive> collision;
  std::vector<std::uint8_t> texture_rgb;  // kTextureWidth x kTextureHeight
};

/// Deterministic in (model, instance). @throws std::invalid_argument if the instance's
/// category is not `model`.
ObjectGeometry BuildObjectGeometry(const CategoryModel& model, const ObjectInstance& o);

}  // namespace seekbench::scenes
