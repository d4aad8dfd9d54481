#pragma once
// Chamfer distance between curves: the mean distance from each point of one to the nearest
// point of the other, both ways. Curves are sampled densely first, so the figure measures the
// curves, not their vertex spacing.
#include <vector>

#include <opencv2/core/types.hpp>

namespace celkit {

struct ChamferDistance {
  double a_to_b = 0, b_to_a = 0;
  double mean() const { return 0.5 * (a_to_b + b_to_a); }
};

// Between two point sets. Throws InputError if either is empty.
ChamferDistance chamfer_distance(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b);

// The points of closed polylines: every vertex, and each edge divided evenly into pieces of at
// most `spacing` pixels. Vertices closer than that stay as they are, so a mean over the points
// weighs a stretch by its vertices where they are denser than `spacing`.
std::vector<cv::Point2d> sample_closed_polylines(const std::vector<std::vector<cv::Point2d>>& polylines,
                                                 double spacing = 0.25);

// The same for one open polyline, both ends included.
std::vector<cv::Point2d> sample_polyline(const std::vector<cv::Point2d>& line, double spacing = 0.25);

}  // namespace celkit
