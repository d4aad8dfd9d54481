#include <celkit/core/mask_metrics.h>

#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>

namespace celkit {

double iou(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size()) throw InputError("masks differ in size");
  const int intersection = cv::countNonZero(a & b);
  const int uni = cv::countNonZero(a | b);
  return uni == 0 ? 1.0 : static_cast<double>(intersection) / uni;
}

namespace {

cv::Mat outline(const cv::Mat& mask) {
  cv::Mat inside = mask != 0, eroded;
  cv::erode(inside, eroded, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}), {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
  return inside & ~eroded;
}

// The largest distance from a pixel of `from` to the nearest pixel of `to` (both outlines).
double directed(const cv::Mat& from, const cv::Mat& to) {
  cv::Mat distance;
  cv::distanceTransform(~to, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double worst = 0;
  cv::minMaxLoc(distance, nullptr, &worst, nullptr, nullptr, from);
  return worst;
}

}  // namespace

double hausdorff_distance(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size()) throw InputError("masks differ in size");
  const cv::Mat ea = outline(a), eb = outline(b);
  const bool empty_a = cv::countNonZero(ea) == 0, empty_b = cv::countNonZero(eb) == 0;
  if (empty_a || empty_b) return empty_a && empty_b ? 0.0 : std::numeric_limits<double>::infinity();
  return std::max(directed(ea, eb), directed(eb, ea));
}

cv::Mat mask_from_image(const cv::Mat& image) {
  cv::Mat channel;
  const int c = image.channels();
  cv::extractChannel(image, channel, (c == 2 || c == 4) ? c - 1 : 0);
  return channel > 0.5 * full_scale(image.depth());
}

}  // namespace celkit
