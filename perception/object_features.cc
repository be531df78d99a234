#include "perception/object_features.h"

#include <pcl/features/normal_3d.h>
#include <pcl/features/vfh.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/octree.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "perception/internal/pcl_cloud.h"

namespace seekbench::perception {
namespace {

constexpr int kHueBins = 12, kSatBins = 4, kGrayBins = 4;
constexpr int kColorLength = kHueBins * kSatBins + kGrayBins;
static_assert(kColorLength == kColourBins);

cv::HOGDescriptor Hog(const FeatureParams& p) {
  const int cell = std::max(4, p.crop_px / 6);
  return cv::HOGDescriptor(cv::Size(p.crop_px, p.crop_px), cv::Size(2 * cell, 2 * cell),
                           cv::Size(cell, cell), cv::Size(cell, cell), 9);
}

std::vector<float> Vfh(const PointCloud& cloud, const std::vector<int>& idx,
                       const Eigen::Vector3d& vp, const FeatureParams& p) {
  auto pts = internal::ToPclXyz(cloud, idx);
  auto down = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(pts);
  grid.setLeafSize(p.voxel_m, p.voxel_m, p.voxel_m);
  grid.filter(*down);
  if (down->size() < 10) return {};
  // PCL's octree rather than its FLANN kd-tree (tabletop.cc says why).
  auto tree = std::make_shared<pcl::search::Octree<pcl::PointXYZ>>(p.normal_radius_m);
  auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(down);
  ne.setSearchMethod(tree);
  ne.setRadiusSearch(p.normal_radius_m);
  ne.setViewPoint(vp.x(), vp.y(), vp.z());
  ne.compute(*normals);
  // Points whose neighbourhood was too small have NaN normals; drop them.
  auto pts_ok = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  auto normals_ok = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  for (std::size_t i = 0; i < down->size(); ++i) {
    if (!std::isfinite((*normals)[i].normal_x)) continue;
    pts_ok->push_back((*down)[i]);
    normals_ok->push_back((*normals)[i]);
  }
  if (pts_ok->size() < 10) return {};
  pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
  vfh.setInputCloud(pts_ok);
  vfh.setInputNormals(normals_ok);
  vfh.setSearchMethod(tree);  // Feature requires one; the global descriptor searches nothing
  vfh.setViewPoint(vp.x(), vp.y(), vp.z());
  pcl::PointCloud<pcl::VFHSignature308> out;
  vfh.compute(out);
  if (out.size() != 1) return {};
  return internal::UnitVfh(out[0]);
}

std::vector<float> Appearance(const RgbImage& rgb, const ObjectCandidate& c,
                              const FeatureParams& p) {
  if (rgb.width <= 0 || c.image_roi.empty() || c.pixels.empty()) return {};
  // Crop (grown by 10% each side) and mask of the cluster's pixels, closed over the stride.
  const int gu = std::max(2, (c.image_roi.u1 - c.image_roi.u0) / 10);
  const int gv = std::max(2, (c.image_roi.v1 - c.image_roi.v0) / 10);
  const cv::Rect box(cv::Point(std::max(0, c.image_roi.u0 - gu), std::max(0, c.image_roi.v0 - gv)),
                     cv::Point(std::min(rgb.width, c.image_roi.u1 + gu),
                               std::min(rgb.height, c.image_roi.v1 + gv)));
  const cv::Mat image(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data.data()));
  cv::Mat mask = cv::Mat::zeros(box.size(), CV_8U);
  for (int px : c.pixels) {
    const int u = px % rgb.width - box.x, v = px / rgb.width - box.y;
    if (u >= 0 && v >= 0 && u < box.width && v < box.height) mask.at<std::uint8_t>(v, u) = 255;
  }
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  const cv::Mat crop = image(box);
  cv::Mat hsv;
  cv::cvtColor(crop, hsv, cv::COLOR_RGB2HSV);
  std::vector<float> f(kColorLength, 0.0f);
  int n = 0;
  for (int v = 0; v < hsv.rows; ++v) {
    for (int u = 0; u < hsv.cols; ++u) {
      if (!mask.at<std::uint8_t>(v, u)) continue;
      const cv::Vec3b q = hsv.at<cv::Vec3b>(v, u);  // H in [0, 180), S and V in [0, 255]
      if (q[1] < 40 || q[2] < 40) {
        f[kHueBins * kSatBins + std::min(kGrayBins - 1, q[2] * kGrayBins / 256)] += 1;
      } else {
        const int hb = std::min(kHueBins - 1, q[0] * kHueBins / 180);
        const int sb = std::min(kSatBins - 1, (q[1] - 40) * kSatBins / 216);
        f[hb * kSatBins + sb] += 1;
      }
      ++n;
    }
  }
  if (n == 0) return {};
  for (float& v : f) v /= n;
  // HOG of the grey crop with the background set to the object's mean grey.
  cv::Mat gray;
  cv::cvtColor(crop, gray, cv::COLOR_RGB2GRAY);
  const cv::Scalar mean = cv::mean(gray, mask);
  cv::Mat filled(gray.size(), CV_8U, cv::Scalar(mean[0]));
  gray.copyTo(filled, mask);
  cv::Mat small;
  cv::resize(filled, small, cv::Size(p.crop_px, p.crop_px), 0, 0, cv::INTER_AREA);
  std::vector<float> hog;
  Hog(p).compute(small, hog);
  f.insert(f.end(), hog.begin(), hog.end());
  return f;
}

}  // namespace

int AppearanceLength(const FeatureParams& p) {
  return kColorLength + static_cast<int>(Hog(p).getDescriptorSize());
}

ObjectFeatures ComputeFeatures(const PointCloud& cloud_W, const ObjectCandidate& c,
                               const Eigen::Vector3d& viewpoint_W, const RgbImage& rgb,
                               const FeatureParams& params) {
  ObjectFeatures f;
  f.extent_m = c.extent_m;
  if (!c.point_indices.empty()) f.vfh = Vfh(cloud_W, c.point_indices, viewpoint_W, params);
  f.appearance = Appearance(rgb, c, params);
  return f;
}

}  // namespace seekbench::perception
