#include <celkit/core/segment_crossing.h>

#include <cmath>

namespace celkit {

std::optional<SegmentCrossing> segment_crossing(cv::Point2d p, cv::Point2d p2, cv::Point2d q, cv::Point2d q2) {
  const cv::Point2d r = p2 - p, s = q2 - q;
  const double d = r.x * s.y - r.y * s.x;
  if (std::abs(d) < 1e-12) return std::nullopt;
  const double t = ((q - p).x * s.y - (q - p).y * s.x) / d, u = ((q - p).x * r.y - (q - p).y * r.x) / d;
  if (t < 0 || t > 1 || u < 0 || u > 1) return std::nullopt;
  return SegmentCrossing{t, u};
}

}  // namespace celkit
