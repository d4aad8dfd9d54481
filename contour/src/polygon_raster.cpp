#include <celkit/contour/polygon_raster.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace celkit::contour {

cv::Mat rasterize_polygons(const std::vector<Polygon>& polygons, cv::Size size) {
  cv::Mat mask(size, CV_8U, cv::Scalar(0));
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(size.height));
  for (const auto& polygon : polygons) {
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
      const cv::Point2d p = polygon[j], q = polygon[i];
      if (p.y == q.y) continue;
      // Rows whose centre line y = row is crossed, half-open at the top end.
      const double lo = std::min(p.y, q.y), hi = std::max(p.y, q.y);
      const int first = std::max(0, static_cast<int>(std::ceil(lo)));
      const int last = std::min(size.height - 1, static_cast<int>(std::ceil(hi)) - 1);
      for (int row = first; row <= last; ++row) {
        crossings[static_cast<std::size_t>(row)].push_back(p.x + (row - p.y) * (q.x - p.x) / (q.y - p.y));
      }
    }
  }
  for (int row = 0; row < size.height; ++row) {
    auto& xs = crossings[static_cast<std::size_t>(row)];
    std::sort(xs.begin(), xs.end());
    uchar* line = mask.ptr<uchar>(row);
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int x0 = std::max(0, static_cast<int>(std::ceil(xs[k])));
      const int x1 = std::min(size.width, static_cast<int>(std::ceil(xs[k + 1])));
      if (x1 > x0) std::fill(line + x0, line + x1, uchar{255});
    }
  }
  return mask;
}

cv::Mat polygon_coverage(const std::vector<Polygon>& polygons, cv::Size size, int n) {
  // Sub-pixel centres x - 1/2 + (i + 1/2) / n are the centres of a grid n times finer.
  std::vector<Polygon> fine = polygons;
  for (auto& polygon : fine)
    for (auto& p : polygon) p = {(p.x + 0.5) * n - 0.5, (p.y + 0.5) * n - 0.5};
  cv::Mat coverage;
  cv::resize(rasterize_polygons(fine, {size.width * n, size.height * n}), coverage, size, 0, 0, cv::INTER_AREA);
  coverage.convertTo(coverage, CV_32F, 1.0 / 255);
  return coverage;
}

}  // namespace celkit::contour
