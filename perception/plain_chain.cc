#include "perception/plain_chain.h"

#include <pcl/console/print.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/vfh.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <limits>
#include <numeric>

#include "perception/internal/pcl_cloud.h"

namespace seekbench::perception {

PlainChainResult RunPlainPclChain(const PointCloud& cloud_W, const Eigen::Vector3d& vp,
                                  const Recognizer& recognizer) {
  using Xyz = pcl::PointCloud<pcl::PointXYZ>;
  internal::QuietPcl();
  PlainChainResult out;
  std::vector<int> all(cloud_W.points.size());
  std::iota(all.begin(), all.end(), 0);
  const Xyz::Ptr raw = internal::ToPclXyz(cloud_W, all);
  auto cloud = std::make_shared<Xyz>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(raw);
  grid.setLeafSize(0.01f, 0.01f, 0.01f);
  grid.filter(*cloud);
  const std::size_t original = cloud->size();
  if (original < 100) return out;

  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setMaxIterations(100);
  seg.setDistanceThreshold(0.01);
  Xyz::Ptr table_inliers;
  pcl::ModelCoefficients::Ptr table_coeff;
  while (cloud->size() > 0.3 * original) {
    auto inliers = std::make_shared<pcl::PointIndices>();
    auto coeff = std::make_shared<pcl::ModelCoefficients>();
    seg.setInputCloud(cloud);
    seg.segment(*inliers, *coeff);
    if (inliers->indices.size() < 50) break;
    pcl::ExtractIndices<pcl::PointXYZ> extract;
    extract.setInputCloud(cloud);
    extract.setIndices(inliers);
    if (!table_inliers && std::abs(coeff->values[2]) > 0.98) {
      const double h = -coeff->values[3] / coeff->values[2];
      if (h >= 0.4 && h <= 1.1) {
        table_inliers = std::make_shared<Xyz>();
        extract.filter(*table_inliers);
        table_coeff = coeff;
        out.table_found = true;
        out.table_height_m = h;
      }
    }
    extract.setNegative(true);
    auto rest = std::make_shared<Xyz>();
    extract.filter(*rest);
    cloud = rest;
  }
  if (!table_inliers) return out;
  const Xyz::Ptr hull = internal::ProjectAndHull(table_inliers, nullptr, table_coeff).hull;
  if (hull->size() < 3) return out;
  pcl::ExtractPolygonalPrismData<pcl::PointXYZ> prism;
  prism.setInputCloud(cloud);
  prism.setInputPlanarHull(hull);
  prism.setHeightLimits(0.01, 0.45);
  prism.setViewPoint(static_cast<float>(vp.x()), static_cast<float>(vp.y()),
                     static_cast<float>(vp.z()));
  auto above = std::make_shared<pcl::PointIndices>();
  prism.segment(*above);
  auto objects = std::make_shared<Xyz>();
  pcl::copyPointCloud(*cloud, *above, *objects);
  if (objects->empty()) return out;
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(objects);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(0.02);
  ec.setMinClusterSize(10);
  ec.setMaxClusterSize(std::numeric_limits<int>::max());
  ec.setSearchMethod(tree);
  ec.setInputCloud(objects);
  ec.extract(clusters);
  RecognizerParams geometry_only;
  geometry_only.appearance_weight = 0;
  for (const auto& c : clusters) {
    auto pts = std::make_shared<Xyz>();
    pcl::copyPointCloud(*objects, c, *pts);
    PlainChainCluster r;
    r.num_points = static_cast<int>(pts->size());
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const auto& q : *pts) {
      const Eigen::Vector3d p(q.x, q.y, q.z);
      mean += p;
      lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    r.centroid_W = mean / pts->size();
    auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(pts);
    ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    ne.setRadiusSearch(0.03);
    ne.setViewPoint(vp.x(), vp.y(), vp.z());
    ne.compute(*normals);
    pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
    vfh.setInputCloud(pts);
    vfh.setInputNormals(normals);
    vfh.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    vfh.setViewPoint(vp.x(), vp.y(), vp.z());
    pcl::PointCloud<pcl::VFHSignature308> sig;
    vfh.compute(sig);
    if (sig.size() == 1) {
      ObjectFeatures f;
      f.vfh = internal::UnitVfh(sig[0]);
      f.extent_m = hi - lo;
      r.label = recognizer.Recognize(f, geometry_only).label;
    }
    out.clusters.push_back(std::move(r));
  }
  return out;
}

}  // namespace seekbench::perception
