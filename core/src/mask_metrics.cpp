#include <celkit/core/mask_metrics.h>

#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>

namespace celkit {

double iou(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size()) throw InputError("masks differ in size");
  const int intersection = cv::countNonZero(a & b);
  const int uni = cv::countNonZero(a | b);
  return uni == 0 ? 1.0 : static_cast<double>(intersection) / uni;
}

cv::Mat mask_from_image(const cv::Mat& image) {
  cv::Mat channel;
  const int c = image.channels();
  cv::extractChannel(image, channel, (c == 2 || c == 4) ? c - 1 : 0);
  return channel > 0.5 * full_scale(image.depth());
}

}  // namespace celkit
