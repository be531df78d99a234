#include "perception/tabletop.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace seekbench::perception {
namespace {

// Point in the table frame (u along the length, v across).
Eigen::Vector2d ToTable(const TableRegion& t, const Eigen::Vector3f& p) {
  const double dx = p.x() - t.center_W.x(), dy = p.y() - t.center_W.y();
  const double c = std::cos(t.yaw_rad), s = std::sin(t.yaw_rad);
  return {c * dx + s * dy, -s * dx + c * dy};
}

bool InFootprint(const TableRegion& t, const Eigen::Vector2d& uv, double margin) {
  return std::abs(uv.x()) <= 0.5 * t.length_m + margin &&
         std::abs(uv.y()) <= 0.5 * t.width_m + margin;
}

// Height of the horizontal plane with the most points within +-inlier of it: a 1D consensus
// over candidate heights at 2 mm spacing (the plane is known to be horizontal).
std::pair<double, int> FitHorizontalPlane(const std::vector<double>& z, double lo, double hi,
                                          double inlier) {
  const double step = 0.002;
  const int bins = static_cast<int>(std::ceil((hi - lo) / step)) + 1;
  std::vector<int> hist(bins, 0);
  for (double v : z) {
    const int b = static_cast<int>((v - lo) / step);
    if (b >= 0 && b < bins) ++hist[b];
  }
  const int half = std::max(1, static_cast<int>(inlier / step));
  int best = -1, best_count = 0, window = 0;
  for (int b = 0; b < bins; ++b) {
    window += hist[b];
    if (b - 2 * half - 1 >= 0) window -= hist[b - 2 * half - 1];
    // The plane is the topmost dense slab: ties go to the higher one.
    if (window >= best_count) {
      best_count = window;
      best = b - half;
    }
  }
  if (best < 0) return {0.0, 0};
  // Refine: mean of the inliers.
  const double h0 = lo + (best + 0.5) * step;
  double sum = 0;
  int n = 0;
  for (double v : z) {
    if (std::abs(v - h0) <= inlier) sum += v, ++n;
  }
  return {n ? sum / n : h0, n};
}

struct VoxelKey {
  int x, y, z;
  bool operator==(const VoxelKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct VoxelHash {
  std::size_t operator()(const VoxelKey& k) const {
    return (static_cast<std::size_t>(k.x) * 73856093u) ^
           (static_cast<std::size_t>(k.y) * 19349663u) ^
           (static_cast<std::size_t>(k.z) * 83492791u);
  }
};

}  // namespace

TabletopResult SegmentTabletop(const PointCloud& cloud_W, const TableRegion& table,
                               const TabletopParams& params) {
  TabletopResult result;
  // 1. The plane: points over the (shrunk) footprint near the prior height.
  std::vector<double> z;
  for (const auto& p : cloud_W.points) {
    if (std::abs(p.z() - table.height_m) > params.plane_search_m) continue;
    if (!InFootprint(table, ToTable(table, p), -0.03)) continue;
    z.push_back(p.z());
  }
  const auto [h, inliers] =
      FitHorizontalPlane(z, table.height_m - params.plane_search_m,
                         table.height_m + params.plane_search_m, params.plane_inlier_m);
  result.plane_inliers = inliers;
  if (inliers < params.min_plane_points) return result;
  result.plane_found = true;
  result.plane_height_m = h;

  // 2. The prism above the footprint, voxelized for clustering.
  std::vector<int> above;
  for (int i = 0; i < static_cast<int>(cloud_W.points.size()); ++i) {
    const auto& p = cloud_W.points[i];
    const double dz = p.z() - h;
    if (dz < params.above_plane_m || dz > params.max_object_height_m) continue;
    if (!InFootprint(table, ToTable(table, p), params.footprint_margin_m)) continue;
    above.push_back(i);
  }
  const double leaf = params.cluster_voxel_m;
  std::unordered_map<VoxelKey, std::vector<int>, VoxelHash> voxels;
  for (int i : above) {
    const auto& p = cloud_W.points[i];
    voxels[{static_cast<int>(std::floor(p.x() / leaf)), static_cast<int>(std::floor(p.y() / leaf)),
            static_cast<int>(std::floor(p.z() / leaf))}]
        .push_back(i);
  }
  // 3. Connected components over the 26-neighbourhood (Euclidean clustering at one voxel).
  std::unordered_map<VoxelKey, int, VoxelHash> label;
  std::vector<std::vector<int>> clusters;
  // Deterministic order: sort voxel keys.
  std::vector<VoxelKey> keys;
  keys.reserve(voxels.size());
  for (const auto& kv : voxels) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end(), [](const VoxelKey& a, const VoxelKey& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  });
  for (const VoxelKey& seed : keys) {
    if (label.count(seed)) continue;
    const int id = static_cast<int>(clusters.size());
    clusters.emplace_back();
    std::vector<VoxelKey> stack{seed};
    label[seed] = id;
    while (!stack.empty()) {
      const VoxelKey k = stack.back();
      stack.pop_back();
      const auto& pts = voxels[k];
      clusters[id].insert(clusters[id].end(), pts.begin(), pts.end());
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const VoxelKey n{k.x + dx, k.y + dy, k.z + dz};
            if (voxels.count(n) && !label.count(n)) {
              label[n] = id;
              stack.push_back(n);
            }
          }
    }
  }
  // 4. Describe each cluster.
  const bool color = cloud_W.colors.size() == cloud_W.points.size();
  for (auto& idx : clusters) {
    if (static_cast<int>(idx.size()) < params.min_cluster_points) continue;
    std::sort(idx.begin(), idx.end());
    ObjectCandidate o;
    o.num_points = static_cast<int>(idx.size());
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Vector3d rgb = Eigen::Vector3d::Zero();
    double zmax = h;
    for (int i : idx) {
      mean += cloud_W.points[i].cast<double>();
      zmax = std::max(zmax, static_cast<double>(cloud_W.points[i].z()));
      if (color) rgb += cloud_W.colors[i].cast<double>() / 255.0;
    }
    mean /= idx.size();
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (int i : idx) {
      const Eigen::Vector2d d = cloud_W.points[i].head<2>().cast<double>() - mean.head<2>();
      cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    const Eigen::Vector2d major = eig.eigenvectors().col(1), minor = eig.eigenvectors().col(0);
    double a0 = 1e9, a1 = -1e9, b0 = 1e9, b1 = -1e9;
    for (int i : idx) {
      const Eigen::Vector2d d = cloud_W.points[i].head<2>().cast<double>() - mean.head<2>();
      a0 = std::min(a0, d.dot(major)), a1 = std::max(a1, d.dot(major));
      b0 = std::min(b0, d.dot(minor)), b1 = std::max(b1, d.dot(minor));
    }
    o.extent_m = Eigen::Vector3d(a1 - a0, b1 - b0, zmax - h);
    if (o.extent_m.y() < params.min_cluster_thickness_m) continue;
    o.yaw_rad = std::atan2(major.y(), major.x());
    const Eigen::Vector2d centre =
        mean.head<2>() + major * 0.5 * (a0 + a1) + minor * 0.5 * (b0 + b1);
    o.centroid_W = Eigen::Vector3d(centre.x(), centre.y(), h + 0.5 * (zmax - h));
    o.mean_rgb = (rgb / idx.size()).cast<float>();
    o.point_indices = std::move(idx);
    result.objects.push_back(std::move(o));
  }
  return result;
}

}  // namespace seekbench::perception
