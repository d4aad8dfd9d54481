#pragma once
// Where two line segments cross.
#include <optional>

#include <opencv2/core/types.hpp>

namespace celkit {

struct SegmentCrossing {
  double along_first = 0;   // fraction along p -> p2, in [0, 1]
  double along_second = 0;  // fraction along q -> q2, in [0, 1]
};

// The crossing of p-p2 with q-q2, ends included; nothing for parallel or disjoint segments.
std::optional<SegmentCrossing> segment_crossing(cv::Point2d p, cv::Point2d p2, cv::Point2d q, cv::Point2d q2);

}  // namespace celkit
