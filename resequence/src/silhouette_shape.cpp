#include <celkit/resequence/silhouette_shape.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace celkit::resequence {
namespace {

constexpr double kDistanceUnits = 16;  // CV_16U steps per shape pixel

double at_or_infinity(double worst, bool empty_a, bool empty_b) {
  if (empty_a && empty_b) return 0;
  if (empty_a || empty_b) return std::numeric_limits<double>::infinity();
  return worst;
}

// The largest distance to b's outline over a's outline pixels, in 1/16 shape pixels.
int directed(const SilhouetteShape& a, const SilhouetteShape& b) {
  int worst = 0;
  for (const cv::Point& p : a.outline) worst = std::max<int>(worst, b.distance.at<std::uint16_t>(p));
  return worst;
}

}  // namespace

ShapeFrame shape_frame(cv::Rect bounds, int side, int grid) {
  ShapeFrame frame;
  const int margin = 2 + std::max(bounds.width, bounds.height) / 50;
  frame.region = cv::Rect(bounds.x - margin, bounds.y - margin, bounds.width + 2 * margin, bounds.height + 2 * margin);
  frame.scale = std::min(1.0, static_cast<double>(side) / std::max(frame.region.width, frame.region.height));
  frame.grid = grid;
  return frame;
}

SilhouetteShape silhouette_shape(const cv::Mat& mask, const ShapeFrame& frame) {
  // The region may reach past the frame: pad with outside.
  cv::Mat region(frame.region.size(), CV_8U, cv::Scalar(0));
  const cv::Rect inside = frame.region & cv::Rect(0, 0, mask.cols, mask.rows);
  if (!inside.empty()) {
    const cv::Mat in = mask(inside) != 0;
    in.copyTo(region(inside - frame.region.tl()));
  }
  const cv::Size size(std::max(1, static_cast<int>(std::lround(region.cols * frame.scale))),
                      std::max(1, static_cast<int>(std::lround(region.rows * frame.scale))));
  cv::Mat small;
  cv::resize(region, small, size, 0, 0, cv::INTER_AREA);
  small = small >= 128;
  cv::Mat eroded;
  cv::erode(small, eroded, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}), {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
  const cv::Mat edge = small & ~eroded;
  SilhouetteShape shape;
  cv::findNonZero(edge, shape.outline);
  if (shape.outline.empty()) return shape;
  cv::Mat distance;
  cv::distanceTransform(~edge, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance.convertTo(shape.distance, CV_16U, kDistanceUnits);
  shape.descriptor.resize(static_cast<std::size_t>(frame.grid) * frame.grid);
  for (int gy = 0; gy < frame.grid; ++gy) {
    for (int gx = 0; gx < frame.grid; ++gx) {
      const int x = std::min(size.width - 1, static_cast<int>((gx + 0.5) * size.width / frame.grid));
      const int y = std::min(size.height - 1, static_cast<int>((gy + 0.5) * size.height / frame.grid));
      const double px = distance.at<float>(y, x) / frame.scale;
      shape.descriptor[static_cast<std::size_t>(gy) * frame.grid + gx] =
          static_cast<std::uint8_t>(std::min(255.0, std::round(px)));
    }
  }
  return shape;
}

double hausdorff(const SilhouetteShape& a, const SilhouetteShape& b, const ShapeFrame& frame) {
  if (a.empty() || b.empty()) return at_or_infinity(0, a.empty(), b.empty());
  const int worst = std::max(directed(a, b), directed(b, a));
  return worst / kDistanceUnits / frame.scale;
}

double hausdorff_lower_bound(const SilhouetteShape& a, const SilhouetteShape& b) {
  if (a.empty() || b.empty()) return at_or_infinity(0, a.empty(), b.empty());
  // Bytes throughout, so that the compiler can take 16 or 32 of them at a time.
  const std::uint8_t *p = a.descriptor.data(), *q = b.descriptor.data();
  std::uint8_t worst = 0;
  for (std::size_t i = 0; i < a.descriptor.size(); ++i) {
    const std::uint8_t d = p[i] > q[i] ? static_cast<std::uint8_t>(p[i] - q[i]) : static_cast<std::uint8_t>(q[i] - p[i]);
    worst = std::max(worst, d);
  }
  return std::max(0, int{worst} - 1);
}

}  // namespace celkit::resequence
