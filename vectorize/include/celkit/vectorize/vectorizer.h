#pragma once
// Line art to a stroke graph (BetweenIT Sec. 3.1's representation): ink -> a one-pixel skeleton
// (Guo-Hall thinning) -> a graph of pixel chains -> cleanup (junctions merged, spurs pruned,
// gaps closed) -> strokes smoothed, centred on their ink (cross_section.h) and simplified, with the
// line's thickness at every vertex, and split at sharp corners, which become salient points too
// -> the strokes chained into the lines the artist drew (continuation.h) -> each T's node moved
// from the skeleton's branch point to where the drawn lines cross (junction_placement.h).
#include <opencv2/core/mat.hpp>

#include <celkit/core/stroke_graph.h>
#include <celkit/vectorize/consolidation.h>
#include <celkit/vectorize/continuation.h>
#include <celkit/vectorize/faint_marks.h>
#include <celkit/vectorize/graph_cleanup.h>

namespace celkit::vectorize {

struct VectorizeOptions {
  ConsolidateOptions consolidate;  // rough keys: bundles of passes into one line
  CleanupOptions cleanup;
  double smoothing_px = 1.5;     // Gaussian along each stroke (sigma, pixels of arc length)
  double simplify_px = 0.25;     // Douglas-Peucker tolerance after smoothing, on the position ...
  double simplify_width_px = 0.5;  // ... and on the thickness
  double corner_degrees = 60;    // a turn sharper than this, over a line width, splits a stroke
  ContinuationOptions continuation;  // strokes joined into the drawn lines (the graph's chains)
  FaintMarkOptions faint;            // marks lighter than the ink threshold (scans only)
};

// What the vectorizer measured on the key and chose.
struct VectorizeReport {
  double line_width = 0;            // typical_line_width() of the ink
  double lines_per_100_widths = 0;  // of the key as drawn (0 when consolidation was forced on)
  bool consolidated = false;
  std::size_t faint_marks = 0;      // lines among the graph's that are faint marks
};

// From an ink mask (CV_8U, nonzero = ink). An empty mask gives an empty graph of its size.
StrokeGraph vectorize_ink(const cv::Mat& ink, const VectorizeOptions& options = {}, VectorizeReport* report = nullptr);

// From a scan or photograph: ink_mask() then vectorize_ink(), and the lines' look fitted to the
// scan (line_appearance.h); then, on a key kept as drawn, the faint marks (faint_marks.h) traced
// the same way and appended (a consolidated key is a rough drawing cleaned up, whose light
// passes are the roughs). The second form takes the scan's ink mask already found.
StrokeGraph vectorize_image(const cv::Mat& image, const VectorizeOptions& options = {}, VectorizeReport* report = nullptr);
StrokeGraph vectorize_image(const cv::Mat& image, const cv::Mat& ink, const VectorizeOptions& options = {},
                            VectorizeReport* report = nullptr);

// The graph's chains per 100 line widths of its strokes' length: how often its lines break.
double lines_per_100_widths(const StrokeGraph& graph, double line_width);

// The plain baseline: the same thinning traced into polylines, node to node, with the same
// thickness measure, and nothing else (no merging, pruning, gap closing, smoothing).
StrokeGraph plain_skeleton(const cv::Mat& ink);

}  // namespace celkit::vectorize
