#pragma once
// Drawing a stroke graph as ink: each segment a quadrilateral from one vertex's width to the
// next, each vertex a disc of its width, so the line has round joins and ends.
#include <opencv2/core/mat.hpp>

#include <celkit/core/stroke_graph.h>

namespace celkit {

// CV_8U, 255 where ink is drawn, 0 elsewhere, the size given (pixel centres at integer
// coordinates, as everywhere in celkit). Widths under a pixel are drawn a pixel wide.
cv::Mat render_strokes(const StrokeGraph& graph, cv::Size size);

// The same drawing antialiased as a renderer (or a scanner) leaves it: CV_8U, each pixel the
// share of its area the strokes cover, 0-255, at the strokes' own widths (a line narrower than a
// pixel is lighter, not wider). The share is found from the distance to the stroke's edge, which
// is exact for a straight edge along the axes and keeps the mean and the reach of the exact share
// at any angle; where strokes overlap, the larger share. A redraw in this form is comparable
// with a scan's grey edges.
cv::Mat render_strokes_antialiased(const StrokeGraph& graph, cv::Size size);

// The graph drawn as its scan looks: the antialiased coverage blurred by the graph's
// appearance.edge_blur_px and darkened by its appearance.darkness, dark lines on white (255),
// CV_8U of the graph's size.
cv::Mat render_line_art(const StrokeGraph& graph);

// Line art as grey in [0, 1] (CV_32F): the mean of its colour channels, alpha composited over
// white. Any depth and 1 to 4 channels.
cv::Mat line_art_grey(const cv::Mat& image);

}  // namespace celkit
