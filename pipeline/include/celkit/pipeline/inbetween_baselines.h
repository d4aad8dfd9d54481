#pragma once
// The raster inbetweens a user already has, against which celkit's is measured (`celkit eval
// inbetween`). Keys are celkit images of one size (any channels and depth); every result is
// premultiplied RGBA CV_32FC4, t in [0, 1] from key A to key B.
#include <opencv2/core/mat.hpp>

namespace celkit::pipeline {

// Key A for t < 1/2, else key B (holding a drawing: what animation on twos does).
cv::Mat nearest_key(const cv::Mat& key_a, const cv::Mat& key_b, double t);

// (1 - t) A + t B, premultiplied.
cv::Mat cross_dissolve(const cv::Mat& key_a, const cv::Mat& key_b, double t);

// The silhouette from a linear blend of the keys' signed distance fields (alpha >= 1/2), filled
// with the cross-dissolve (the nearest dissolved colour where it is transparent).
cv::Mat sdf_blend_dissolve(const cv::Mat& key_a, const cv::Mat& key_b, double t);

// Optical-flow midpoint warping: DIS flow (OpenCV, medium preset) on the luminances both ways;
// A pulled back by t of the flow A->B and B by 1 - t of the flow B->A, then dissolved.
cv::Mat flow_midpoint(const cv::Mat& key_a, const cv::Mat& key_b, double t);

}  // namespace celkit::pipeline
