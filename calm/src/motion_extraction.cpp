#include <celkit/calm/motion_extraction.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/register/elastic_registration.h>

namespace celkit::calm {
namespace {

// Each pin's miss spread by a Gaussian about it, the weights solved so that all pins hold at
// once where their Gaussians overlap (one row a pin).
void apply_pins(cv::Mat& positions, const std::vector<MotionPin>& pins, double radius) {
  if (pins.empty()) return;
  const MotionField registered(positions.clone());
  const int n = static_cast<int>(pins.size());
  const auto gauss = [radius](cv::Point2d a, cv::Point2d b) {
    const cv::Point2d d = a - b;
    return std::exp(-d.dot(d) / (2 * radius * radius));
  };
  cv::Mat kernel(n, n, CV_64F), miss(n, 2, CV_64F), weights;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) kernel.at<double>(i, j) = gauss(pins[i].from, pins[j].from);
    const cv::Point2d d = pins[i].to - registered(pins[i].from);
    miss.at<double>(i, 0) = d.x, miss.at<double>(i, 1) = d.y;
  }
  cv::solve(kernel, miss, weights, cv::DECOMP_SVD);
  for (int y = 0; y < positions.rows; ++y) {
    auto* row = positions.ptr<cv::Point2f>(y);
    for (int x = 0; x < positions.cols; ++x) {
      cv::Point2d add(0, 0);
      for (int i = 0; i < n; ++i) add += gauss({static_cast<double>(x), static_cast<double>(y)}, pins[i].from) *
                                         cv::Point2d(weights.at<double>(i, 0), weights.at<double>(i, 1));
      row[x] += cv::Point2f(add);
    }
  }
}

}  // namespace

cv::Mat stroke_distance_field(const StrokeGraph& frame, double radius) {
  const cv::Mat ink = render_strokes(frame, cv::Size(frame.width, frame.height));
  cv::Mat distance;
  cv::distanceTransform(255 - ink, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::min(distance / radius, 1.0, distance);
  return distance;
}

cv::Point2d MotionField::operator()(cv::Point2d p) const {
  const double x = std::clamp(p.x, 0.0, positions_.cols - 1.0), y = std::clamp(p.y, 0.0, positions_.rows - 1.0);
  const int x0 = std::min(static_cast<int>(x), positions_.cols - 2), y0 = std::min(static_cast<int>(y), positions_.rows - 2);
  const double fx = x - x0, fy = y - y0;
  const auto at = [&](int yy, int xx) { return cv::Point2d(positions_.at<cv::Point2f>(yy, xx)); };
  const cv::Point2d moved = (1 - fy) * ((1 - fx) * at(y0, x0) + fx * at(y0, x0 + 1)) +
                            fy * ((1 - fx) * at(y0 + 1, x0) + fx * at(y0 + 1, x0 + 1));
  return moved + (p - cv::Point2d(x, y));  // outside the frame: moved as its nearest edge point
}

StrokeGraph MotionField::deform(const StrokeGraph& frame) const {
  StrokeGraph out = frame;
  for (auto& s : out.strokes)
    for (auto& v : s.points) v.position = (*this)(v.position);
  for (auto& n : out.nodes) n.position = (*this)(n.position);
  return out;
}

MotionField extract_motion(const StrokeGraph& frame_1, const StrokeGraph& frame_2, const MotionOptions& options) {
  if (frame_1.width != frame_2.width || frame_1.height != frame_2.height)
    throw InputError("motion extraction: the frames differ in size");
  if (frame_1.width < 2 || frame_1.height < 2) throw InputError("motion extraction: a frame under 2x2 pixels");
  const cv::Size full(frame_1.width, frame_1.height);
  const double shrink = std::ldexp(1.0, -options.scale);
  const cv::Size small(std::max(2, static_cast<int>(std::lround(full.width * shrink))),
                       std::max(2, static_cast<int>(std::lround(full.height * shrink))));
  cv::Mat d1, d2;
  cv::resize(stroke_distance_field(frame_1, options.field_radius), d1, small, 0, 0, cv::INTER_AREA);
  cv::resize(stroke_distance_field(frame_2, options.field_radius), d2, small, 0, 0, cv::INTER_AREA);
  // Destination frame 1, source frame 2: each pixel of frame 1 gets its position in frame 2.
  registration::ElasticOptions elastic;
  elastic.finest_level = 0;
  const registration::Registration r = registration::register_elastic(d2, d1, elastic);
  cv::Mat positions;
  cv::resize(r.source_positions(), positions, full, 0, 0, cv::INTER_LINEAR);
  const double sx = static_cast<double>(full.width) / small.width, sy = static_cast<double>(full.height) / small.height;
  for (int y = 0; y < positions.rows; ++y) {
    auto* row = positions.ptr<cv::Point2f>(y);
    // A small-image pixel centre c is at full-image position (c + 0.5) s - 0.5.
    for (int x = 0; x < positions.cols; ++x)
      row[x] = cv::Point2f(static_cast<float>((row[x].x + 0.5) * sx - 0.5), static_cast<float>((row[x].y + 0.5) * sy - 0.5));
  }
  apply_pins(positions, options.pins, options.pin_radius);
  return MotionField(std::move(positions));
}

}  // namespace celkit::calm
