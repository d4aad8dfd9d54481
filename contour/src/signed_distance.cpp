#include <celkit/contour/signed_distance.h>

#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>

namespace celkit::contour {

cv::Mat signed_distance(const cv::Mat& mask) {
  const cv::Mat inside = mask != 0;
  cv::Mat to_inside, to_outside;
  // Distance from an outside pixel to the nearest inside pixel centre, and vice versa; the edge
  // lies half a pixel before either.
  cv::distanceTransform(~inside, to_inside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::distanceTransform(inside, to_outside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const cv::Mat sdf = to_inside - to_outside;
  cv::Mat half = cv::Mat(mask.size(), CV_32F, cv::Scalar(-0.5));
  half.setTo(0.5, ~inside);
  return sdf - half;
}

cv::Mat sdf_blend(const cv::Mat& mask_a, const cv::Mat& mask_b, double t) {
  if (mask_a.size() != mask_b.size()) throw InputError("SDF blend: the masks differ in size");
  const cv::Mat blend = (1.0 - t) * signed_distance(mask_a) + t * signed_distance(mask_b);
  return blend < 0;
}

}  // namespace celkit::contour
