#include <celkit/core/rgba.h>

#include <algorithm>
#include <vector>

#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>

namespace celkit {

cv::Mat straight_rgba(const cv::Mat& image) {
  if (image.empty()) throw InputError("empty image");
  cv::Mat f;
  image.convertTo(f, CV_32F, 1.0 / full_scale(image.depth()));
  std::vector<cv::Mat> c;
  cv::split(f, c);
  const cv::Mat opaque = cv::Mat::ones(f.size(), CV_32F);
  std::vector<cv::Mat> rgba;
  switch (c.size()) {
    case 1: rgba = {c[0], c[0], c[0], opaque}; break;
    case 2: rgba = {c[0], c[0], c[0], c[1]}; break;
    case 3: rgba = {c[0], c[1], c[2], opaque}; break;
    default: rgba = {c[0], c[1], c[2], c[3]};
  }
  cv::Mat out;
  cv::merge(rgba, out);
  return out;
}

cv::Mat premultiply(const cv::Mat& straight) {
  CV_Assert(straight.type() == CV_32FC4);
  cv::Mat out = straight.clone();
  out.forEach<cv::Vec4f>([](cv::Vec4f& p, const int*) { p[0] *= p[3], p[1] *= p[3], p[2] *= p[3]; });
  return out;
}

cv::Mat unpremultiply(const cv::Mat& premultiplied, int depth) {
  CV_Assert(premultiplied.type() == CV_32FC4);
  cv::Mat out = premultiplied.clone();
  out.forEach<cv::Vec4f>([](cv::Vec4f& p, const int*) {
    const float a = std::clamp(p[3], 0.0f, 1.0f);
    for (int k = 0; k < 3; ++k) p[k] = a > 0 ? std::clamp(p[k] / a, 0.0f, 1.0f) : 0.0f;
    p[3] = a;
  });
  out.convertTo(out, depth, full_scale(depth));
  return out;
}

cv::Mat over(const cv::Mat& a, const cv::Mat& b) {
  CV_Assert(a.type() == CV_32FC4 && b.type() == CV_32FC4 && a.size() == b.size());
  cv::Mat out(a.size(), CV_32FC4);
  for (int y = 0; y < a.rows; ++y) {
    const cv::Vec4f* pa = a.ptr<cv::Vec4f>(y);
    const cv::Vec4f* pb = b.ptr<cv::Vec4f>(y);
    cv::Vec4f* o = out.ptr<cv::Vec4f>(y);
    for (int x = 0; x < a.cols; ++x) o[x] = pa[x] + (1 - pa[x][3]) * pb[x];
  }
  return out;
}

}  // namespace celkit
