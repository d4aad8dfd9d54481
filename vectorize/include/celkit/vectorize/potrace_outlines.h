#pragma once
// potrace (Selinger 2003), the outline tracer users already have, as a reference: the ink's
// outlines as smooth closed curves. It traces the boundary of the ink, not its centreline, so it
// is compared on what both give: the ink they cover and where its edge lies.
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace celkit::vectorize {

// Closed outlines (even-odd: outer edges and holes) in celkit pixel coordinates, curves
// flattened to 0.25 px. Throws NumericError if potrace fails.
std::vector<std::vector<cv::Point2d>> potrace_outlines(const cv::Mat& ink);

}  // namespace celkit::vectorize
