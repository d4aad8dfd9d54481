#pragma once
// Pictures of layered shapes: label images in colour, and contours drawn over them.
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace celkit::pipeline {

// A distinct colour per layer id (8-bit RGB), the same in every picture celkit draws.
cv::Scalar layer_colour(int id);

// A label image (value = layer id) as 8-bit RGB: each layer in its colour, 0 as white.
cv::Mat colour_labels(const cv::Mat& labels);

// Polylines (closed, or open) drawn onto an 8-bit RGB image, anti-aliased, at sub-pixel precision.
void draw_polylines(cv::Mat& rgb, const std::vector<std::vector<cv::Point2d>>& lines, cv::Scalar colour,
                    int thickness = 1, bool closed = true);

}  // namespace celkit::pipeline
