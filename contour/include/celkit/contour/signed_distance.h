#pragma once
// Signed distance fields of silhouettes, and their linear blend: the plain shape inbetween a
// user already has (and the baseline the RBF contours are measured against).
#include <opencv2/core/mat.hpp>

namespace celkit::contour {

// CV_32F: at each pixel centre, the distance in pixels to the silhouette's edge (the crack
// between inside and outside pixels), negative inside. The mask is CV_8U, nonzero = inside.
cv::Mat signed_distance(const cv::Mat& mask);

// The silhouette where (1 - t) sdf(a) + t sdf(b) < 0. CV_8U 0/255.
cv::Mat sdf_blend(const cv::Mat& mask_a, const cv::Mat& mask_b, double t);

}  // namespace celkit::contour
