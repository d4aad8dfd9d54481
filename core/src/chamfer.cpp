#include <celkit/core/chamfer.h>

#include <cmath>


#include <celkit/core/error.h>
#include <celkit/core/nearest_points.h>

namespace celkit {
namespace {

double mean_nearest(const std::vector<cv::Point2d>& from, const std::vector<cv::Point2d>& to) {
  double sum = 0;
  for (const auto& hit : NearestPoints(to).nearest(from)) sum += hit.distance;
  return sum / static_cast<double>(from.size());
}

}  // namespace

ChamferDistance chamfer_distance(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b) {
  if (a.empty() || b.empty()) throw InputError("Chamfer distance: a curve is empty");
  return {mean_nearest(a, b), mean_nearest(b, a)};
}

std::vector<cv::Point2d> sample_closed_polylines(const std::vector<std::vector<cv::Point2d>>& polylines,
                                                 double spacing) {
  std::vector<cv::Point2d> points;
  for (const auto& line : polylines) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      const cv::Point2d p = line[i], q = line[(i + 1) % line.size()];
      const int steps = std::max(1, static_cast<int>(std::ceil(cv::norm(q - p) / spacing)));
      for (int k = 0; k < steps; ++k) points.push_back(p + (q - p) * (static_cast<double>(k) / steps));
    }
  }
  return points;
}

std::vector<cv::Point2d> sample_polyline(const std::vector<cv::Point2d>& line, double spacing) {
  std::vector<cv::Point2d> points;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const cv::Point2d a = line[i - 1], b = line[i];
    const int steps = std::max(1, static_cast<int>(std::ceil(cv::norm(b - a) / spacing)));
    for (int k = 0; k < steps; ++k) points.push_back(a + (b - a) * (static_cast<double>(k) / steps));
  }
  if (!line.empty()) points.push_back(line.back());
  return points;
}

}  // namespace celkit
