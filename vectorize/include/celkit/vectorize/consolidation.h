#pragma once
// Rough keys consolidated into the lines the artist meant (issue 13; the aim of Liu et al.'s
// StrokeAggregator 2018 and Favreau et al.'s "Fidelity vs. Simplicity" 2016, done here on the
// ink before tracing rather than on vector strokes):
//  - close_bundles: passes drawn side by side less than a gap apart become one band of ink (a
//    morphological closing with a disc as wide as the gap), so that the skeleton runs along the
//    bundle's centre and the band's width is the bundle's;
//  - a spur a few line widths long that hangs from a junction is a pass overshooting the corner
//    or the line it meets: graph_cleanup's prune_spurs takes it off, given `overshoot_px`.
// Both are measured in the drawing's own line width, so that a key scanned at twice the
// resolution consolidates the same.
#include <cstddef>

#include <opencv2/core/mat.hpp>

namespace celkit::vectorize {

// Whether to consolidate: always, never, or when the key looks sketchy. A line drawn once runs
// on for many of its widths between the points where it breaks into another (a junction, an
// end); overdrawn passes break every few widths, at every place where one pass leaves the
// bundle. `Auto` vectorizes the key as it is and consolidates it if its lines are shorter than
// 100 / `sketchy_lines_per_100_widths` widths on average (chains per length of line, counted in
// line widths), and it has at least `sketchy_min_lines` lines: a drawing of a few short bold
// lines is no sketch. Measured: the 14 jostc clean keys 1.35-4.11, the kid's line art 3.1-3.3,
// the 12 jostc rough keys 5.5-16.8 (pencil on paper the highest) with 76 to 266 lines as drawn.
enum class Consolidate { Off, On, Auto };

struct ConsolidateOptions {
  Consolidate mode = Consolidate::Auto;
  double gap_widths = 1.5;        // passes closer than this many line widths merge
  double overshoot_widths = 4.0;  // spurs from a junction shorter than this many line widths go
  double sketchy_lines_per_100_widths = 4.8;  // Auto consolidates above this ...
  std::size_t sketchy_min_lines = 20;         // ... when the key has at least this many lines
};

// The mean width of the ink's lines: its area over the length of its thinned skeleton, at
// least 1 px. 1 for an empty mask. The second form takes the skeleton already thinned.
double typical_line_width(const cv::Mat& ink);
double typical_line_width(const cv::Mat& ink, const cv::Mat& skeleton);

// The ink (CV_8U, nonzero = ink) with gaps up to `gap_px` across closed (rounded to the nearest even
// number of pixels: a closing with a disc 2r + 1 px across), 0/255.
cv::Mat close_bundles(const cv::Mat& ink, double gap_px);

}  // namespace celkit::vectorize
