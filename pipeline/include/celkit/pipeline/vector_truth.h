#pragma once
// The topology of a vector ground truth as its drawing shows it: the SVG's centrelines on the
// raster, and the junctions and free ends that a person sees in them, wherever the artist's
// pen happened to lift.
#include <cstddef>
#include <filesystem>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace celkit::pipeline {

struct VectorTruth {
  std::vector<std::vector<cv::Point2d>> polylines;  // raster pixels
  std::vector<cv::Point2d> junctions, ends;
  std::size_t strokes = 0;  // the SVG's paths (before any splitting into visible runs)
};

// The centrelines of an SVG, its viewBox scaled onto a raster of `size`. With `visible_ink`
// (the line art, CV_8U nonzero = ink), only the parts within 2 px of ink are kept: ground truth
// that includes strokes hidden behind fills (kid/vector_gt) is then compared like with like.
// The candidates for junctions are the ends that touch another line (a T), the crossings
// between lines (an X); candidates within 2 px are one, and a candidate is a junction where
// three branches or more leave it. Where two passes of ink run together before they part, the
// junction is where they part, a line width apart: a path that folds back over itself (a spur
// drawn out and back in one path, as hair and feather hooks are) and leaves its first pass, and
// a stroke that ends on a line tangentially and leaves it. Ends are the free ends of open paths
// and the tips of such folds.
VectorTruth read_vector_truth(const std::filesystem::path& svg, cv::Size size, const cv::Mat& visible_ink = {},
                              double line_width = 0);

}  // namespace celkit::pipeline
