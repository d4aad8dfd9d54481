#include <celkit/register/still_pixels.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>

namespace celkit::registration {

StillPixels still_pixels(const cv::Mat& key_a, const cv::Mat& key_b) {
  if (key_a.size() != key_b.size() || key_a.type() != CV_32FC4 || key_b.type() != CV_32FC4)
    throw NumericError("still_pixels: the keys must be premultiplied RGBA of one size");
  StillPixels still;
  still.agree.create(key_a.size(), CV_8U);
  for (int y = 0; y < key_a.rows; ++y) {
    const cv::Vec4f* a = key_a.ptr<cv::Vec4f>(y);
    const cv::Vec4f* b = key_b.ptr<cv::Vec4f>(y);
    uchar* s = still.agree.ptr<uchar>(y);
    for (int x = 0; x < key_a.cols; ++x) {
      float worst = 0;
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(a[x][c] - b[x][c]));
      s[x] = worst <= kStillTolerance;
    }
  }
  cv::addWeighted(key_a, 0.5, key_b, 0.5, 0, still.keys);
  const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::erode(still.keys, still.low, square, {-1, -1}, 1, cv::BORDER_REPLICATE);
  cv::dilate(still.keys, still.high, square, {-1, -1}, 1, cv::BORDER_REPLICATE);
  return still;
}

cv::Mat still_weight(const StillPixels& still, const cv::Mat& inbetween) {
  if (inbetween.size() != still.keys.size() || inbetween.type() != CV_32FC4)
    throw NumericError("still_weight: the inbetween must be premultiplied RGBA of the keys' size");
  cv::Mat is_still = still.agree.clone();
  for (int y = 0; y < inbetween.rows; ++y) {
    const cv::Vec4f* v = inbetween.ptr<cv::Vec4f>(y);
    const cv::Vec4f* lo = still.low.ptr<cv::Vec4f>(y);
    const cv::Vec4f* hi = still.high.ptr<cv::Vec4f>(y);
    uchar* s = is_still.ptr<uchar>(y);
    for (int x = 0; x < inbetween.cols; ++x)
      for (int c = 0; c < 4 && s[x]; ++c)
        s[x] = v[x][c] >= lo[x][c] - kStillTolerance && v[x][c] <= hi[x][c] + kStillTolerance;
  }
  // A pixel beside one that is not still is at distance 1 from it: weight 1/3 with the default
  // ramp. With every pixel still (identical keys) the distance is large and the weight 1.
  cv::Mat distance, weight;
  cv::distanceTransform(is_still, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance.convertTo(weight, CV_32F, 1 / kStillRampPx);
  cv::min(weight, 1.0, weight);
  return weight;
}

void keep_still_pixels(const StillPixels& still, cv::Mat& inbetween) {
  const cv::Mat weight = still_weight(still, inbetween);
  for (int y = 0; y < inbetween.rows; ++y) {
    const cv::Vec4f* keys = still.keys.ptr<cv::Vec4f>(y);
    const float* w = weight.ptr<float>(y);
    cv::Vec4f* out = inbetween.ptr<cv::Vec4f>(y);
    for (int x = 0; x < inbetween.cols; ++x)
      if (w[x] > 0) out[x] = (1 - w[x]) * out[x] + w[x] * keys[x];
  }
}

}  // namespace celkit::registration
