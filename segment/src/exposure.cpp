#include <celkit/segment/exposure.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include <celkit/core/image_io.h>

namespace celkit::segment {
namespace {

constexpr int kStride = 4;
constexpr double kFlat = 1e-3;  // a channel this flat (unit range) is left as it is
// Flicker moves a channel by a few per cent: a correction beyond these bounds is not flicker (a
// cut, a blank frame, the character filling the frame) and is clamped to them.
constexpr double kMaxGain = 1.25, kMaxOffset = 0.1;

template <typename T>
void accumulate(const cv::Mat& rgb, double full, std::array<double, 3>& sum, std::array<double, 3>& squares,
                double& count) {
  for (int y = 0; y < rgb.rows; y += kStride) {
    const T* p = rgb.ptr<T>(y);
    for (int x = 0; x < rgb.cols; x += kStride) {
      for (int k = 0; k < 3; ++k) {
        const double v = p[3 * x + k] / full;
        sum[k] += v, squares[k] += v * v;
      }
      ++count;
    }
  }
}

}  // namespace

ChannelStats channel_stats(const cv::Mat& rgb) {
  CV_Assert(rgb.channels() == 3);
  std::array<double, 3> sum{0, 0, 0}, squares{0, 0, 0};
  double count = 0;
  const double full = full_scale(rgb.depth());
  switch (rgb.depth()) {
    case CV_8U: accumulate<std::uint8_t>(rgb, full, sum, squares, count); break;
    case CV_16U: accumulate<std::uint16_t>(rgb, full, sum, squares, count); break;
    default: accumulate<float>(rgb, full, sum, squares, count); break;
  }
  ChannelStats s;
  for (int k = 0; k < 3; ++k) {
    s.mean[k] = sum[k] / std::max(count, 1.0);
    s.deviation[k] = std::sqrt(std::max(0.0, squares[k] / std::max(count, 1.0) - s.mean[k] * s.mean[k]));
  }
  return s;
}

ChannelStats mean_stats(const std::vector<ChannelStats>& frames) {
  ChannelStats s;
  for (const ChannelStats& f : frames)
    for (int k = 0; k < 3; ++k) s.mean[k] += f.mean[k] / frames.size(), s.deviation[k] += f.deviation[k] / frames.size();
  return s;
}

cv::Mat match_exposure(const cv::Mat& rgb, const ChannelStats& reference) {
  const ChannelStats own = channel_stats(rgb);
  std::array<double, 3> gain{}, offset{};  // unit range: v' = gain v + offset
  for (int k = 0; k < 3; ++k) {
    if (own.deviation[k] <= kFlat) {
      gain[k] = 1, offset[k] = 0;
      continue;
    }
    gain[k] = std::clamp(reference.deviation[k] / own.deviation[k], 1 / kMaxGain, kMaxGain);
    offset[k] = std::clamp(reference.mean[k] - gain[k] * own.mean[k], -kMaxOffset, kMaxOffset);
  }
  const double full = full_scale(rgb.depth());
  cv::Mat out(rgb.size(), rgb.type());
  if (rgb.depth() == CV_8U) {
    cv::Mat lut(1, 256, CV_8UC3);
    for (int v = 0; v < 256; ++v)
      for (int k = 0; k < 3; ++k)
        lut.at<cv::Vec3b>(0, v)[k] = cv::saturate_cast<std::uint8_t>((gain[k] * v / full + offset[k]) * full);
    cv::LUT(rgb, lut, out);
    return out;
  }
  std::vector<cv::Mat> planes;
  cv::split(rgb, planes);
  for (int k = 0; k < 3; ++k) {
    planes[k].convertTo(planes[k], planes[k].depth(), gain[k], offset[k] * full);
    if (rgb.depth() == CV_32F) cv::min(cv::max(planes[k], 0.0), 1.0, planes[k]);
  }
  cv::merge(planes, out);
  return out;
}

}  // namespace celkit::segment
