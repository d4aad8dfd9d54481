#pragma once
// The pixels a segment's drawing can touch: the box of its two ends widened by `reach` px,
// clipped to the image (pixel centres at integer coordinates). Shared by the two drawers of
// strokes in core (stroke_raster.cpp, key_ink.cpp).
#include <algorithm>
#include <cmath>

#include <opencv2/core/types.hpp>

namespace celkit {

inline cv::Rect segment_box(cv::Point2d a, cv::Point2d b, double reach, cv::Size size) {
  const cv::Point lo(static_cast<int>(std::floor(std::min(a.x, b.x) - reach)), static_cast<int>(std::floor(std::min(a.y, b.y) - reach)));
  const cv::Point hi(static_cast<int>(std::ceil(std::max(a.x, b.x) + reach)) + 1, static_cast<int>(std::ceil(std::max(a.y, b.y) + reach)) + 1);
  return cv::Rect(lo, hi) & cv::Rect({0, 0}, size);
}

}  // namespace celkit
