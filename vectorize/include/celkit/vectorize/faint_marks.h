#pragma once
// Faint marks: hatching, shading strokes and light construction lines, drawn with less pressure
// than the ink threshold keeps (ink_mask.h), so that they would vanish from the redraw (issue 13:
// "short marks (hatching, specks in the drawing) stay as their own short strokes").
//
// A mark a pixel wide or less, antialiased, is a broken trail of grey pixels, many lighter than
// any threshold that paper noise allows. Smoothed across a pixel, its contrast becomes a
// continuous ridge: the marks are the smoothed contrast, less its opening, above a level that the
// paper's own noise sets, away from the lines already found, traced by the same pipeline as the
// ink (with the ink's light fragments, light_fragments() below). A faint mark is lighter than the
// lines, not narrower in its trail, so its drawn width is the ink it holds: the contrast summed
// across it, over the lines' darkness. Drawn again it is as light as on paper.
#include <opencv2/core/mat.hpp>

#include <celkit/core/stroke_graph.h>

namespace celkit::vectorize {

struct FaintMarkOptions {
  bool enabled = true;
  double smoothing_px = 0.7;      // Gaussian sigma across the mark before the threshold ...
  double surround_px = 3;         // ... less its opening by a disc of this radius
  double min_contrast = 0.06;     // the smoothed contrast a mark has at least ...
  double noise_multiple = 5;      // ... and at least this many times the paper's noise
  double clearance_px = 2;        // marks are found this far from the ink (past its antialiased
                                  // edge), then followed on along their ridge up to 1 px from it
  double min_length_px = 3;       // shorter trails (specks, grain) are not marks
};

// CV_8U 0/255, the faint marks' pixels. `contrast` is ink_contrast() of the scan, `ink` its ink
// mask. The paper's noise is the robust spread (1.4826 x the median absolute deviation) of the
// smoothed contrast more than 6 px from any ink. A mark found clear of the ink is followed on
// towards it as far as its ridge goes, so that a hatch that meets a line or a speck keeps its end.
cv::Mat faint_mark_mask(const cv::Mat& contrast, const cv::Mat& ink, const FaintMarkOptions& options);

// The ink's light fragments, CV_8U 0/255: its connected parts (8-connected) whose darkest contrast
// is under kFragmentOfDarkness of the ink's darkness (its 95th percentile contrast). A faint mark
// is darker where two cross or the pen pressed: there it passes the ink threshold in specks, and
// the specks, traced as lines, cut the mark into pieces. They belong with the faint marks.
inline constexpr double kFragmentOfDarkness = 0.75;
cv::Mat light_fragments(const cv::Mat& contrast, const cv::Mat& ink);

// Gives each stroke of `marks` the width of the ink it holds: the median over its length (every
// 0.5 px) of the contrast summed across it (1.5 px either side), over the lines' `darkness`, as
// a line w wide of that darkness holds w x darkness of contrast across it.
void measure_faint_widths(StrokeGraph& marks, const cv::Mat& contrast, double darkness);

// Appends `marks` to `lines` with new ids, nodes, strokes and chains.
void append_marks(StrokeGraph& lines, const StrokeGraph& marks);

// The scan's marks, its ink and its faint marks, as they would lie on clean white paper (CV_8U
// grey, 255 = paper), for scores written for renders on white: AnimeInbet's Chamfer distance
// counts every pixel below 99 % of white as ink, so a grey paper is ink everywhere and paper
// grain or compression noise is ink wherever it is. The paper's tone is divided out
// (ink_contrast), and so is its noise: blank paper (further than kBlankPaperReach from any ink or
// faint mark) reaches a contrast whose kPaperNoiseQuantile is the paper's noise ceiling, and only
// contrast above it is a mark, rescaled so black stays black. Blank paper starts just past the
// lines' antialiased edges, because a JPEG's ringing crowds the lines: on jostc clean 4-0 and 7-0,
// with blank paper taken only over 10 px from the ink, it stayed a mark around every line (the
// ink mask drawn again scored 6.06 and 5.45 against the marks; from 3 px, 1.51 and 1.05). A render
// on white paper, noiseless, comes back as its own grey. Throws InputError as ink_mask() does.
inline constexpr double kBlankPaperReach = 3.0;      // px: past the lines' antialiased edges
inline constexpr double kPaperNoiseQuantile = 0.999;  // of blank paper's contrast
cv::Mat marks_on_white(const cv::Mat& image);

}  // namespace celkit::vectorize
