#pragma once
// Comparing binary masks (CV_8U, nonzero = inside).
#include <opencv2/core/mat.hpp>

namespace celkit {

// Intersection over union of two masks of the same size; 1 if both are empty.
// Throws InputError if the sizes differ.
double iou(const cv::Mat& a, const cv::Mat& b);

// A mask from any image: alpha > half scale if it has an alpha channel (2 or 4 channels),
// else the first channel > half scale. CV_8U, 0/255.
cv::Mat mask_from_image(const cv::Mat& image);

}  // namespace celkit
