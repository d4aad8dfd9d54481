#pragma once
// Colour images as the inbetweening stages hold them: CV_32FC4 RGBA in [0, 1], straight
// (unassociated) alpha in and out, premultiplied inside, so that warping and blending do not
// bleed the colour of transparent pixels.
#include <opencv2/core/mat.hpp>

namespace celkit {

// Any celkit image (grey, grey+alpha, RGB, RGBA; any depth) as straight RGBA CV_32FC4:
// grey repeated, alpha 1 where it has none.
cv::Mat straight_rgba(const cv::Mat& image);

cv::Mat premultiply(const cv::Mat& straight);

// Premultiplied CV_32FC4 as a straight RGBA celkit image of `depth` (CV_8U, CV_16U or CV_32F),
// clamped to [0, 1]; colour 0 where alpha is 0.
cv::Mat unpremultiply(const cv::Mat& premultiplied, int depth);

// a over b, both premultiplied.
cv::Mat over(const cv::Mat& a, const cv::Mat& b);

}  // namespace celkit
