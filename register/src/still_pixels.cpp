#include <celkit/register/still_pixels.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>

namespace celkit::registration {
namespace {

bool within(const cv::Vec4f& v, const cv::Vec4f& low, const cv::Vec4f& high) {
  for (int c = 0; c < 4; ++c)
    if (v[c] < low[c] - kStillTolerance || v[c] > high[c] + kStillTolerance) return false;
  return true;
}

}  // namespace

StillPixels still_pixels(const cv::Mat& key_a, const cv::Mat& key_b, const cv::Mat& slow) {
  if (key_a.size() != key_b.size() || key_a.type() != CV_32FC4 || key_b.type() != CV_32FC4)
    throw NumericError("still_pixels: the keys must be premultiplied RGBA of one size");
  if (!slow.empty() && (slow.size() != key_a.size() || slow.type() != CV_8U))
    throw NumericError("still_pixels: the slow pixels must be a mask of the keys' size");
  StillPixels still{key_a, key_b, cv::Mat(key_a.size(), CV_8U), {}, {}};
  const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::Mat low_a, high_a, low_b, high_b;
  cv::erode(key_a, low_a, square, {-1, -1}, 1, cv::BORDER_REPLICATE);
  cv::dilate(key_a, high_a, square, {-1, -1}, 1, cv::BORDER_REPLICATE);
  cv::erode(key_b, low_b, square, {-1, -1}, 1, cv::BORDER_REPLICATE);
  cv::dilate(key_b, high_b, square, {-1, -1}, 1, cv::BORDER_REPLICATE);
  // Where the keys agree, the range is the keys' mean's; where they moved, both keys' together.
  cv::Mat mean;
  cv::addWeighted(key_a, 0.5, key_b, 0.5, 0, mean);
  cv::erode(mean, still.low, square, {-1, -1}, 1, cv::BORDER_REPLICATE);
  cv::dilate(mean, still.high, square, {-1, -1}, 1, cv::BORDER_REPLICATE);
  for (int y = 0; y < key_a.rows; ++y) {
    const cv::Vec4f *a = key_a.ptr<cv::Vec4f>(y), *b = key_b.ptr<cv::Vec4f>(y);
    const cv::Vec4f *la = low_a.ptr<cv::Vec4f>(y), *ha = high_a.ptr<cv::Vec4f>(y);
    const cv::Vec4f *lb = low_b.ptr<cv::Vec4f>(y), *hb = high_b.ptr<cv::Vec4f>(y);
    const uchar* moved_little = slow.empty() ? nullptr : slow.ptr<uchar>(y);
    uchar* s = still.still_keys.ptr<uchar>(y);
    cv::Vec4f *low = still.low.ptr<cv::Vec4f>(y), *high = still.high.ptr<cv::Vec4f>(y);
    for (int x = 0; x < key_a.cols; ++x) {
      s[x] = within(a[x], b[x], b[x]);
      if (s[x] || !moved_little || !moved_little[x] || !within(a[x], lb[x], hb[x]) || !within(b[x], la[x], ha[x]))
        continue;
      s[x] = 1;
      for (int c = 0; c < 4; ++c) low[x][c] = std::min(la[x][c], lb[x][c]), high[x][c] = std::max(ha[x][c], hb[x][c]);
    }
  }
  return still;
}

cv::Mat still_weight(const StillPixels& still, const cv::Mat& inbetween) {
  if (inbetween.size() != still.key_a.size() || inbetween.type() != CV_32FC4)
    throw NumericError("still_weight: the inbetween must be premultiplied RGBA of the keys' size");
  cv::Mat is_still = still.still_keys.clone();
  for (int y = 0; y < inbetween.rows; ++y) {
    const cv::Vec4f* v = inbetween.ptr<cv::Vec4f>(y);
    const cv::Vec4f *lo = still.low.ptr<cv::Vec4f>(y), *hi = still.high.ptr<cv::Vec4f>(y);
    uchar* s = is_still.ptr<uchar>(y);
    for (int x = 0; x < inbetween.cols; ++x) s[x] = s[x] && within(v[x], lo[x], hi[x]);
  }
  // A pixel beside one that is not still is at distance 1 from it: weight 1/3 with the default
  // ramp. With every pixel still (identical keys) the distance is large and the weight 1.
  cv::Mat distance, weight;
  cv::distanceTransform(is_still, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance.convertTo(weight, CV_32F, 1 / kStillRampPx);
  cv::min(weight, 1.0, weight);
  return weight;
}

void keep_still_pixels(const StillPixels& still, double t, cv::Mat& inbetween) {
  const cv::Mat weight = still_weight(still, inbetween);
  const float wa = static_cast<float>(1 - t), wb = static_cast<float>(t);
  for (int y = 0; y < inbetween.rows; ++y) {
    const cv::Vec4f *a = still.key_a.ptr<cv::Vec4f>(y), *b = still.key_b.ptr<cv::Vec4f>(y);
    const float* w = weight.ptr<float>(y);
    cv::Vec4f* out = inbetween.ptr<cv::Vec4f>(y);
    for (int x = 0; x < inbetween.cols; ++x)
      if (w[x] > 0) out[x] = (1 - w[x]) * out[x] + w[x] * (wa * a[x] + wb * b[x]);
  }
}

}  // namespace celkit::registration
