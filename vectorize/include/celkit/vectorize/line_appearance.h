#pragma once
// How the scan's lines look, so that the graph drawn again looks like the scan (issue 13: "the
// same antialiasing and the same darkness"). A pencil line, or a scanned one, is grey rather
// than black, and its edge is softer than a renderer's 4 x 4 box filter: the scanner's optics
// and the paper's grain blur it. The appearance is fitted to the scan: the darkness k and the
// edge blur sigma for which k * (the strokes' coverage blurred by sigma) plus a constant (the
// paper's own tone, left out of the redraw, which is on white) is nearest, in least squares, to
// the scan's darkness near the lines.
#include <opencv2/core/mat.hpp>

#include <celkit/core/stroke_graph.h>

namespace celkit::vectorize {

// `image` is the scan the graph was vectorized from (any depth, 1 to 4 channels), of the
// graph's size. Sigma is searched over 0 to 2 px in steps of 0.25 px. An empty graph gets the
// default appearance.
LineAppearance fit_line_appearance(const StrokeGraph& graph, const cv::Mat& image);

}  // namespace celkit::vectorize
