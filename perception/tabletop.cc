#include "perception/tabletop.h"

#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/search/octree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "perception/internal/pcl_cloud.h"

namespace seekbench::perception {

void TabletopParams::Validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("tabletop segmentation: " + what);
  };
  if (!(plane_search_m > 0)) fail("plane_search_m must be > 0");
  if (!(plane_inlier_m > 0 && plane_inlier_m < plane_search_m))
    fail("plane_inlier_m must be in (0, plane_search_m)");
  if (!(max_tilt_deg > 0 && max_tilt_deg < 45)) fail("max_tilt_deg must be in (0, 45)");
  if (ransac_iterations < 1) fail("ransac_iterations must be >= 1");
  if (min_plane_points < 3) fail("min_plane_points must be >= 3");
  if (!(above_plane_m >= 0 && max_object_height_m > above_plane_m))
    fail("above_plane_m must be >= 0 and below max_object_height_m");
  if (!(cluster_tolerance_m > 0)) fail("cluster_tolerance_m must be > 0");
  if (min_cluster_points < 1) fail("min_cluster_points must be >= 1");
  if (!(max_object_extent_m > 0)) fail("max_object_extent_m must be > 0");
}

namespace {

using Xyz = pcl::PointCloud<pcl::PointXYZ>;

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

void Describe(const PointCloud& cloud, double h, const TabletopParams& params, std::vector<int> idx,
              ObjectCandidate* o) {
  std::sort(idx.begin(), idx.end());
  const bool color = cloud.colors.size() == cloud.points.size();
  const bool pixels = cloud.pixels.size() == cloud.points.size() && cloud.width > 0;
  o->num_points = static_cast<int>(idx.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), rgb = Eigen::Vector3d::Zero();
  double zmax = h;
  int u0 = std::numeric_limits<int>::max(), v0 = u0, u1 = -1, v1 = -1;
  for (int i : idx) {
    mean += cloud.points[i].cast<double>();
    zmax = std::max(zmax, static_cast<double>(cloud.points[i].z()));
    if (color) rgb += cloud.colors[i].cast<double>() / 255.0;
    if (pixels) {
      const int px = cloud.pixels[i], u = px % cloud.width, v = px / cloud.width;
      u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
      o->pixels.push_back(px);
    }
  }
  mean /= idx.size();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i : idx) {
    const Eigen::Vector2d d = cloud.points[i].head<2>().cast<double>() - mean.head<2>();
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d major = eig.eigenvectors().col(1), minor = eig.eigenvectors().col(0);
  double a0 = 1e9, a1 = -1e9, b0 = 1e9, b1 = -1e9;
  for (int i : idx) {
    const Eigen::Vector2d d = cloud.points[i].head<2>().cast<double>() - mean.head<2>();
    a0 = std::min(a0, d.dot(major)), a1 = std::max(a1, d.dot(major));
    b0 = std::min(b0, d.dot(minor)), b1 = std::max(b1, d.dot(minor));
  }
  o->extent_m = Eigen::Vector3d(a1 - a0, b1 - b0, zmax - h);
  o->yaw_rad = std::atan2(major.y(), major.x());
  const Eigen::Vector2d centre = mean.head<2>() + major * 0.5 * (a0 + a1) + minor * 0.5 * (b0 + b1);
  o->centroid_W = Eigen::Vector3d(centre.x(), centre.y(), h + 0.5 * (zmax - h));
  o->mean_rgb = (rgb / idx.size()).cast<float>();
  if (pixels) o->image_roi = {u0, v0, u1 + 1, v1 + 1};
  o->merged = o->extent_m.x() > params.max_object_extent_m;
  o->points_W.reserve(idx.size());
  for (int i : idx) o->points_W.push_back(cloud.points[i]);
  o->point_indices = std::move(idx);
}

// Nothing on a table floats: a cluster whose lowest point is floating_m above the plane was cut
// from what carries it where that lies hidden under it (a lamp's stem under its shade, a glass's
// under its bowl). It takes in the clusters below its bottom whose points stand, most of them,
// under its footprint (cells of cluster_tolerance_m, grown by one).
std::vector<std::vector<int>> MergeOverhangs(const PointCloud& cloud, double h,
                                             const TabletopParams& params,
                                             std::vector<std::vector<int>> members) {
  const double cell = params.cluster_tolerance_m;
  auto key = [cell](const Eigen::Vector3f& p, int dx, int dy) {
    return std::make_pair(static_cast<long>(std::floor(p.x() / cell)) + dx,
                          static_cast<long>(std::floor(p.y() / cell)) + dy);
  };
  // Each cluster's lowest and highest point, as clustered.
  std::vector<float> bottom(members.size(), std::numeric_limits<float>::infinity());
  std::vector<float> top(members.size(), -std::numeric_limits<float>::infinity());
  for (std::size_t c = 0; c < members.size(); ++c) {
    for (int i : members[c]) {
      bottom[c] = std::min(bottom[c], cloud.points[i].z());
      top[c] = std::max(top[c], cloud.points[i].z());
    }
  }
  // The largest floating clusters first: each takes what stands under it.
  std::vector<std::size_t> order(members.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return members[a].size() > members[b].size();
  });
  std::vector<bool> taken(members.size(), false);
  for (const std::size_t a : order) {
    if (taken[a] || static_cast<int>(members[a].size()) < params.min_cluster_points) continue;
    const float floor_z = bottom[a];
    if (floor_z - h < params.floating_m) continue;
    std::set<std::pair<long, long>> footprint;
    for (int i : members[a]) {
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) footprint.insert(key(cloud.points[i], dx, dy));
      }
    }
    for (std::size_t b = 0; b < members.size(); ++b) {
      if (b == a || taken[b] || top[b] > floor_z + cell) continue;
      int under = 0;
      for (int i : members[b]) under += footprint.count(key(cloud.points[i], 0, 0)) > 0;
      if (2 * under <= static_cast<int>(members[b].size())) continue;
      members[a].insert(members[a].end(), members[b].begin(), members[b].end());
      taken[b] = true;
    }
  }
  std::vector<std::vector<int>> out;
  for (std::size_t i = 0; i < members.size(); ++i) {
    if (!taken[i]) out.push_back(std::move(members[i]));
  }
  return out;
}

}  // namespace

TabletopResult SegmentTabletop(const PointCloud& cloud_W, const TableRegion& table,
                               const TabletopParams& params) {
  params.Validate();
  internal::QuietPcl();
  TabletopResult result;
  // 1. The plane: RANSAC over points above the prior footprint near the prior height.
  std::vector<int> band;
  for (int i = 0; i < static_cast<int>(cloud_W.points.size()); ++i) {
    const auto& p = cloud_W.points[i];
    if (!p.allFinite() || std::abs(p.z() - table.height_m) > params.plane_search_m) continue;
    if (!InFootprint(table, ToTable(table, p), params.footprint_margin_m)) continue;
    band.push_back(i);
  }
  if (static_cast<int>(band.size()) < params.min_plane_points) return result;
  const Xyz::Ptr band_cloud = internal::ToPclXyz(cloud_W, band);
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(Eigen::Vector3f::UnitZ());
  seg.setEpsAngle(params.max_tilt_deg * M_PI / 180.0);
  seg.setDistanceThreshold(params.plane_inlier_m);
  seg.setMaxIterations(params.ransac_iterations);
  seg.setInputCloud(band_cloud);
  auto inliers = std::make_shared<pcl::PointIndices>();
  auto coeff = std::make_shared<pcl::ModelCoefficients>();
  seg.segment(*inliers, *coeff);
  result.plane_inliers = static_cast<int>(inliers->indices.size());
  if (result.plane_inliers < params.min_plane_points || coeff->values.size() != 4) return result;
  if (coeff->values[2] < 0) {
    for (float& v : coeff->values) v = -v;
  }
  // 2. Inliers inside the prior footprint (a wall at the table's edge crosses the plane's slab;
  // its strip must not widen the hull) projected onto the plane; their convex hull.
  {
    std::vector<int> kept;
    for (int i : inliers->indices)
      if (InFootprint(table, ToTable(table, cloud_W.points[band[i]]), 0.0)) kept.push_back(i);
    if (static_cast<int>(kept.size()) < params.min_plane_points) return result;
    inliers->indices = std::move(kept);
  }
  const auto [projected, hull] = internal::ProjectAndHull(band_cloud, inliers, coeff);
  if (hull->size() < 3) return result;
  double h = 0;
  for (const auto& q : *projected) h += q.z;
  h /= projected->size();
  result.plane_found = true;
  result.plane_height_m = h;
  for (const auto& q : *hull) result.hull_W.emplace_back(q.x, q.y);

  // 3. The prism above the hull (inside the prior footprint).
  std::vector<int> candidates;
  for (int i = 0; i < static_cast<int>(cloud_W.points.size()); ++i) {
    const auto& p = cloud_W.points[i];
    if (!p.allFinite()) continue;
    const double dz = p.z() - h;
    if (dz < params.above_plane_m || dz > params.max_object_height_m) continue;
    if (!InFootprint(table, ToTable(table, p), params.footprint_margin_m)) continue;
    candidates.push_back(i);
  }
  if (candidates.empty()) return result;
  const Xyz::Ptr candidate_cloud = internal::ToPclXyz(cloud_W, candidates);
  pcl::ExtractPolygonalPrismData<pcl::PointXYZ> prism;
  prism.setInputCloud(candidate_cloud);
  prism.setInputPlanarHull(hull);
  prism.setHeightLimits(params.above_plane_m, params.max_object_height_m);
  prism.setViewPoint(static_cast<float>(table.center_W.x()), static_cast<float>(table.center_W.y()),
                     static_cast<float>(h + 10.0));
  pcl::PointIndices in_prism;
  prism.segment(in_prism);
  if (in_prism.indices.empty()) return result;

  // 4. Euclidean clustering of the prism's points.
  auto objects = std::make_shared<Xyz>();
  pcl::copyPointCloud(*candidate_cloud, in_prism, *objects);
  // PCL's octree, not its FLANN kd-tree: the clusters are the same (connected components
  // within the tolerance), but each FLANN radius search enters an OpenMP region (two futex
  // calls, even with one thread) and sorts its results.
  auto tree = std::make_shared<pcl::search::Octree<pcl::PointXYZ>>(params.cluster_tolerance_m);
  tree->setInputCloud(objects);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(params.cluster_tolerance_m);
  ec.setMinClusterSize(1);
  ec.setMaxClusterSize(std::numeric_limits<int>::max());
  ec.setSearchMethod(tree);
  ec.setInputCloud(objects);
  ec.extract(clusters);

  // 5. Each cluster, in the input cloud's indices, described; ordered by the first index.
  std::vector<std::vector<int>> members;
  for (const auto& c : clusters) {
    std::vector<int> idx;
    idx.reserve(c.indices.size());
    for (int j : c.indices) idx.push_back(candidates[in_prism.indices[j]]);
    members.push_back(std::move(idx));
  }
  members = MergeOverhangs(cloud_W, h, params, std::move(members));
  for (auto& idx : members) std::sort(idx.begin(), idx.end());
  std::sort(members.begin(), members.end());
  for (auto& idx : members) {
    if (static_cast<int>(idx.size()) < params.min_cluster_points) continue;
    ObjectCandidate o;
    Describe(cloud_W, h, params, std::move(idx), &o);
    if (o.extent_m.y() < params.min_cluster_thickness_m) continue;
    result.objects.push_back(std::move(o));
  }
  return result;
}

}  // namespace seekbench::perception
