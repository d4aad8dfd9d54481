#pragma once
// The two baselines `celkit eval calm` runs beside temporal noise control, in the same run:
//  - neighbourhood averaging (Noris et al. Sec. 4.2): each vertex of frame i averaged with its
//    nearest points in frames i - 1 and i + 1, p1 <- (p1 + p2 + p3) / 3 (the first and last
//    frame with their one neighbour);
//  - the temporal median of the rasters: each pixel the median of its grey over a window of w
//    frames about it (shifted to fit at the sequence's ends).
#include <vector>

#include <opencv2/core/mat.hpp>

#include <celkit/core/stroke_graph.h>

namespace celkit::pipeline {

std::vector<StrokeGraph> neighbourhood_averaging(const std::vector<StrokeGraph>& frames);

// CV_8U grey frames of one size; w >= 1.
std::vector<cv::Mat> temporal_median(const std::vector<cv::Mat>& grey_frames, int window);

}  // namespace celkit::pipeline
