#include "perception/table_detection.h"

#include <pcl/console/print.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "core/geometry2d.h"
#include "perception/internal/pcl_cloud.h"

namespace seekbench::perception {

void TableDetectionParams::Validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("table detection: " + what);
  };
  if (!(min_height_m >= 0 && max_height_m > min_height_m))
    fail("min_height_m must be >= 0 and below max_height_m");
  if (!(leaf_m > 0 && leaf_m <= 0.1)) fail("leaf_m must be in (0, 0.1]");
  if (!(inlier_m > 0 && inlier_m <= 0.1)) fail("inlier_m must be in (0, 0.1]");
  if (!(max_tilt_deg > 0 && max_tilt_deg < 45)) fail("max_tilt_deg must be in (0, 45)");
  if (max_iterations < 1) fail("max_iterations must be >= 1");
  if (min_points < 3) fail("min_points must be >= 3");
  if (!(close_m >= 0)) fail("close_m must be >= 0");
  if (!(min_width_m > leaf_m)) fail("min_width_m must exceed leaf_m");
  if (!(min_area_m2 >= 0)) fail("min_area_m2 must be >= 0");
  if (max_planes < 1) fail("max_planes must be >= 1");
}

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// The parts of one plane: its inliers rasterized top-down at leaf_m, closed, opened, and split
// into connected components; each large enough component is described as a table.
void SplitPlane(const Cloud& pts, const std::vector<int>& inliers, const Eigen::Vector4d& plane,
                const TableDetectionParams& p, std::vector<DetectedTable>* out) {
  float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
  for (int i : inliers) {
    x0 = std::min(x0, pts[i].x), x1 = std::max(x1, pts[i].x);
    y0 = std::min(y0, pts[i].y), y1 = std::max(y1, pts[i].y);
  }
  const double cell = p.leaf_m;
  const int pad = 2 + static_cast<int>(std::ceil(p.close_m / cell));
  const int w = static_cast<int>((x1 - x0) / cell) + 1 + 2 * pad;
  const int h = static_cast<int>((y1 - y0) / cell) + 1 + 2 * pad;
  auto px = [&](const pcl::PointXYZ& q) {
    return cv::Point(static_cast<int>((q.x - x0) / cell) + pad,
                     static_cast<int>((q.y - y0) / cell) + pad);
  };
  cv::Mat raster = cv::Mat::zeros(h, w, CV_8U);
  for (int i : inliers) raster.at<std::uint8_t>(px(pts[i])) = 255;
  auto kernel = [&](double m) {
    const int k = std::max(1, static_cast<int>(std::lround(m / cell)) | 1);
    return cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k));
  };
  if (p.close_m > 0) cv::morphologyEx(raster, raster, cv::MORPH_CLOSE, kernel(p.close_m));
  cv::morphologyEx(raster, raster, cv::MORPH_OPEN, kernel(p.min_width_m));
  cv::Mat labels;
  const int n = cv::connectedComponents(raster, labels, 8, CV_32S);
  std::vector<std::vector<cv::Point2f>> cells(n);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (const int l = labels.at<int>(v, u); l > 0)
        cells[l].emplace_back(static_cast<float>(x0 + (u - pad + 0.5) * cell),
                              static_cast<float>(y0 + (v - pad + 0.5) * cell));
  std::vector<double> z(n, 0.0);
  std::vector<int> count(n, 0);
  for (int i : inliers) {
    const int l = labels.at<int>(px(pts[i]));
    if (l > 0) z[l] += pts[i].z, ++count[l];
  }
  for (int l = 1; l < n; ++l) {
    if (count[l] < p.min_points) continue;
    std::vector<cv::Point2f> hull;
    cv::convexHull(cells[l], hull, /*clockwise=*/false);
    const double area = cv::contourArea(hull);
    if (area < p.min_area_m2) continue;
    const cv::RotatedRect r = cv::minAreaRect(hull);
    double yaw = r.angle * M_PI / 180.0;
    double length = r.size.width, width = r.size.height;
    if (width > length) {
      std::swap(length, width);
      yaw += M_PI / 2;
    }
    DetectedTable t;
    t.height_m = z[l] / count[l];
    t.plane = plane;
    for (const auto& q : hull) t.hull_W.emplace_back(q.x, q.y);
    t.area_m2 = area;
    t.center_W = Eigen::Vector2d(r.center.x, r.center.y);
    t.yaw_rad = std::fmod(yaw + 2 * M_PI, M_PI);  // heading of the long side in [0, pi)
    t.length_m = length;
    t.width_m = width;
    t.inliers = count[l];
    out->push_back(std::move(t));
  }
}

}  // namespace

std::vector<DetectedTable> DetectTables(const PointCloud& cloud_W, const TableDetectionParams& p) {
  p.Validate();
  internal::QuietPcl();
  std::vector<DetectedTable> tables;
  auto band = std::make_shared<Cloud>();
  for (const auto& q : cloud_W.points) {
    if (!q.allFinite()) continue;
    if (q.z() < p.min_height_m - p.inlier_m || q.z() > p.max_height_m + p.inlier_m) continue;
    band->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  if (static_cast<int>(band->size()) < p.min_points) return tables;
  auto rest = std::make_shared<Cloud>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(band);
  grid.setLeafSize(p.leaf_m, p.leaf_m, p.leaf_m);
  grid.filter(*rest);

  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(Eigen::Vector3f::UnitZ());
  seg.setEpsAngle(p.max_tilt_deg * M_PI / 180.0);
  seg.setDistanceThreshold(p.inlier_m);
  seg.setMaxIterations(p.max_iterations);
  for (int plane_no = 0; plane_no < p.max_planes; ++plane_no) {
    if (static_cast<int>(rest->size()) < p.min_points) break;
    pcl::PointIndices::Ptr inliers(new pcl::PointIndices);
    pcl::ModelCoefficients coeff;
    seg.setInputCloud(rest);
    seg.segment(*inliers, coeff);
    if (static_cast<int>(inliers->indices.size()) < p.min_points || coeff.values.size() != 4) break;
    Eigen::Vector4d plane(coeff.values[0], coeff.values[1], coeff.values[2], coeff.values[3]);
    if (plane.z() < 0) plane = -plane;
    // The height where the inliers are (-d/c is the height at the world origin, metres off
    // for a plane tilted by a fraction of a degree far from it).
    double h = 0;
    for (int i : inliers->indices) h += (*rest)[i].z;
    h /= inliers->indices.size();
    if (h >= p.min_height_m && h <= p.max_height_m) {
      SplitPlane(*rest, inliers->indices, plane, p, &tables);
    }
    pcl::ExtractIndices<pcl::PointXYZ> extract;
    extract.setInputCloud(rest);
    extract.setIndices(inliers);
    extract.setNegative(true);
    auto next = std::make_shared<Cloud>();
    extract.filter(*next);
    rest = next;
  }
  std::sort(tables.begin(), tables.end(), [](const DetectedTable& a, const DetectedTable& b) {
    // Heights in 2 cm steps, so tables at one height order by x.
    const long ha = std::lround(a.height_m * 50), hb = std::lround(b.height_m * 50);
    if (ha != hb) return ha < hb;
    return a.center_W.x() < b.center_W.x();
  });
  return tables;
}

int AssociateTable(const DetectedTable& d, const std::vector<TableRegion>& known, double margin_m,
                   double max_height_error_m) {
  int best = -1;
  double best_dist = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(known.size()); ++i) {
    const TableRegion& t = known[i];
    if (std::abs(t.height_m - d.height_m) > max_height_error_m) continue;
    const Eigen::Vector2d rel = d.center_W - t.center_W;
    const Pose2 X_WT{t.center_W.x(), t.center_W.y(), t.yaw_rad};
    if (!InRect(X_WT, t.length_m, t.width_m, d.center_W, margin_m)) continue;
    if (rel.norm() < best_dist) best_dist = rel.norm(), best = i;
  }
  return best;
}

}  // namespace seekbench::perception
