#include <celkit/pipeline/inbetween_baselines.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <celkit/contour/signed_distance.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/core/rgba.h>
#include <celkit/register/elastic_registration.h>
#include <celkit/register/texture_fill.h>

namespace celkit::pipeline {
namespace {

cv::Mat flow(const cv::Mat& from, const cv::Mat& to) {
  cv::Mat a8, b8, f;
  registration::registration_luminance(from).convertTo(a8, CV_8U, 255);
  registration::registration_luminance(to).convertTo(b8, CV_8U, 255);
  cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM)->calc(a8, b8, f);
  return f;
}

// The premultiplied image read at y + k f(y) for every pixel y.
cv::Mat pull(const cv::Mat& premultiplied, const cv::Mat& f, double k) {
  cv::Mat map(f.size(), CV_32FC2);
  for (int y = 0; y < f.rows; ++y) {
    const cv::Vec2f* d = f.ptr<cv::Vec2f>(y);
    cv::Vec2f* m = map.ptr<cv::Vec2f>(y);
    for (int x = 0; x < f.cols; ++x) m[x] = {static_cast<float>(x + k * d[x][0]), static_cast<float>(y + k * d[x][1])};
  }
  cv::Mat out;
  cv::remap(premultiplied, out, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

}  // namespace

cv::Mat nearest_key(const cv::Mat& key_a, const cv::Mat& key_b, double t) {
  return premultiply(straight_rgba(t < 0.5 ? key_a : key_b));
}

cv::Mat cross_dissolve(const cv::Mat& key_a, const cv::Mat& key_b, double t) {
  cv::Mat out;
  cv::addWeighted(premultiply(straight_rgba(key_a)), 1 - t, premultiply(straight_rgba(key_b)), t, 0, out);
  return out;
}

cv::Mat sdf_blend_dissolve(const cv::Mat& key_a, const cv::Mat& key_b, double t) {
  const cv::Mat silhouette = contour::sdf_blend(mask_from_image(key_a), mask_from_image(key_b), t);
  if (cv::countNonZero(silhouette) == 0) return cv::Mat(key_a.size(), CV_32FC4, cv::Scalar::all(0));
  return premultiply(registration::fill_contour(cross_dissolve(key_a, key_b, t), silhouette));
}

cv::Mat flow_midpoint(const cv::Mat& key_a, const cv::Mat& key_b, double t) {
  // A(x) ~ B(x + f_ab(x)): the point at y at time t came from about y - t f_ab(y) in A.
  const cv::Mat from_a = pull(premultiply(straight_rgba(key_a)), flow(key_a, key_b), -t);
  const cv::Mat from_b = pull(premultiply(straight_rgba(key_b)), flow(key_b, key_a), -(1 - t));
  cv::Mat out;
  cv::addWeighted(from_a, 1 - t, from_b, t, 0, out);
  return out;
}

}  // namespace celkit::pipeline
