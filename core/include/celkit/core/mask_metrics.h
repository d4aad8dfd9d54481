#pragma once
// Comparing binary masks (CV_8U, nonzero = inside).
#include <opencv2/core/mat.hpp>

namespace celkit {

// Intersection over union of two masks of the same size; 1 if both are empty.
// Throws InputError if the sizes differ.
double iou(const cv::Mat& a, const cv::Mat& b);

// The symmetric Hausdorff distance between the outlines of two masks of one size: the largest
// distance, in pixels, from an edge pixel of either (an inside pixel with an outside
// 4-neighbour) to the nearest edge pixel of the other. Infinity if exactly one is empty, 0 if
// both are. Throws InputError if the sizes differ.
double hausdorff_distance(const cv::Mat& a, const cv::Mat& b);

// A mask from any image: alpha > half scale if it has an alpha channel (2 or 4 channels),
// else the first channel > half scale. CV_8U, 0/255.
cv::Mat mask_from_image(const cv::Mat& image);

}  // namespace celkit
