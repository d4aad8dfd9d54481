#include <celkit/kort/shot_motion.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace celkit::kort {
namespace {

// A chain graph's visible segments, sampled every pixel or closer.
std::vector<cv::Point2d> ink_samples(const ChainGraph& g) {
  std::vector<cv::Point2d> out;
  for (const Chain& c : g.chains()) {
    for (std::size_t j = 0; j + 1 < c.points.size(); ++j) {
      if (c.segment_stroke[j] < 0) continue;
      const cv::Point2d p = c.points[j], q = c.points[j + 1];
      const int steps = std::max(1, static_cast<int>(std::ceil(cv::norm(q - p))));
      for (int k = 0; k < steps; ++k) out.push_back(p + (q - p) * (static_cast<double>(k) / steps));
    }
    if (!c.points.empty()) out.push_back(c.points.back());
  }
  return out;
}

// Distance to the nearest sample of `ink`, per pixel of `canvas` (L2, cv::distanceTransform).
cv::Mat distance_to(const std::vector<cv::Point2d>& ink, cv::Size canvas) {
  cv::Mat free(canvas, CV_8U, cv::Scalar(255));
  for (const cv::Point2d& p : ink) {
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    if (x >= 0 && y >= 0 && x < canvas.width && y < canvas.height) free.at<std::uint8_t>(y, x) = 0;
  }
  cv::Mat distance;
  cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return distance;
}

// Each sample of `from`, carried from frame `a` into frame `b`, scored against `to`'s distances;
// a sample carried off the canvas adds its distance to the canvas' edge.
void residuals(const std::vector<cv::Point2d>& from, const Frame& a, const Frame& b, const cv::Mat& to,
               std::vector<float>& out) {
  const cv::Matx22d motion = frame_motion(a, b);
  for (const cv::Point2d& p : from) {
    const cv::Vec2d d = motion * cv::Vec2d(p.x - a.centre.x, p.y - a.centre.y);
    const cv::Point2d q = b.centre + cv::Point2d(d[0], d[1]);
    const double x = std::clamp(q.x, 0.0, to.cols - 1.0), y = std::clamp(q.y, 0.0, to.rows - 1.0);
    const float off = static_cast<float>(std::hypot(q.x - x, q.y - y));
    out.push_back(to.at<float>(static_cast<int>(std::lround(y)), static_cast<int>(std::lround(x))) + off);
  }
}

}  // namespace

double residual_motion(const ChainGraph& a, const ChainGraph& b, double quantile) {
  const std::vector<cv::Point2d> ink_a = ink_samples(a), ink_b = ink_samples(b);
  if (ink_a.empty() || ink_b.empty()) return 0;
  std::vector<float> d;
  d.reserve(ink_a.size() + ink_b.size());
  residuals(ink_a, a.frame_at(-1), b.frame_at(-1), distance_to(ink_b, b.canvas()), d);
  residuals(ink_b, b.frame_at(-1), a.frame_at(-1), distance_to(ink_a, a.canvas()), d);
  const auto k = d.begin() + static_cast<long>(std::clamp(quantile, 0.0, 1.0) * static_cast<double>(d.size() - 1));
  std::nth_element(d.begin(), k, d.end());
  return *k;
}

}  // namespace celkit::kort
