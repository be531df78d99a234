#include "perception/internal/pcl_cloud.h"

#include <pcl/console/print.h>
#include <pcl/filters/project_inliers.h>
#include <pcl/surface/convex_hull.h>

namespace seekbench::perception::internal {

void QuietPcl() {
  static const bool once = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)once;
}

std::vector<float> UnitVfh(const pcl::VFHSignature308& signature) {
  std::vector<float> h(signature.histogram, signature.histogram + 308);
  double sum = 0;
  for (float v : h) sum += v;
  if (sum > 0)
    for (float& v : h) v = static_cast<float>(v / sum);
  return h;
}

pcl::PointCloud<pcl::PointXYZRGB>::Ptr ToPcl(const PointCloud& cloud) {
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  const bool color = cloud.colors.size() == cloud.points.size();
  out->resize(cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    auto& q = (*out)[i];
    q.x = cloud.points[i].x();
    q.y = cloud.points[i].y();
    q.z = cloud.points[i].z();
    if (color) {
      q.r = cloud.colors[i][0];
      q.g = cloud.colors[i][1];
      q.b = cloud.colors[i][2];
    }
  }
  return out;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr ToPclXyz(const PointCloud& cloud,
                                             const std::vector<int>& indices) {
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  out->resize(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const auto& p = cloud.points[indices[i]];
    (*out)[i] = pcl::PointXYZ(p.x(), p.y(), p.z());
  }
  return out;
}

PlaneHull ProjectAndHull(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud,
                         const pcl::PointIndices::Ptr& indices,
                         const pcl::ModelCoefficients::Ptr& plane) {
  PlaneHull out{std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(),
                std::make_shared<pcl::PointCloud<pcl::PointXYZ>>()};
  pcl::ProjectInliers<pcl::PointXYZ> proj;
  proj.setModelType(pcl::SACMODEL_PLANE);
  proj.setInputCloud(cloud);
  if (indices) proj.setIndices(indices);
  proj.setModelCoefficients(plane);
  proj.filter(*out.projected);
  pcl::ConvexHull<pcl::PointXYZ> chull;
  chull.setDimension(2);
  chull.setInputCloud(out.projected);
  chull.reconstruct(*out.hull);
  return out;
}

}  // namespace seekbench::perception::internal
