#pragma once
// Line drawings on paper: the character is the region its ink encloses, even where the outline
// has gaps. LazyBrush (Sykora, Dingliana & Collins 2009, Sec. 3) fills line art by a two-label
// graph cut whose smoothness term is cheap on the ink and dear on the paper, so the cut follows
// the lines and jumps a gap along its shortest crossing. Here the labels are character and
// background; the ink (the colour SVM's character pixels) is the character's hard constraint and
// the paper at the frame's edge the background's (the "outside" of the drawing), so no scribble
// inside the outline is needed. A pocket of paper bounded by ink over a length P, open through a
// gap of g pixels, joins the character when crossing the gap is the cheaper cut:
//   g * (1 + paper_cut_cost) < P.
// A closed outline always fills (g = 0); a shallow bay between two limbs does not (P is barely
// longer than its mouth). The max-flow is OpenCV's Boykov-Kolmogorov (GrabCut's).
#include <opencv2/core/mat.hpp>

namespace celkit::segment {

struct LineArtFillOptions {
  // K: the cost of cutting between two paper pixels, against 1 for cutting beside the ink
  // (LazyBrush's w_pq = 1 + K * I_p with paper at I = 1, ink at 0). A gap closes when the ink
  // around the pocket behind it is at least K + 1 times the gap's width. Measured on the
  // drawings: any K in [32, 64] gives the same masks within 0.001 IoU (README, "line-art").
  double paper_cut_cost = 48;
  // Pixels the silhouette is drawn outside the ink's outer edge, after the fill: a drawn
  // outline has a soft edge that the SVM's ink class stops short of, and a silhouette traced
  // around a drawing keeps a margin. 0 keeps the ink's own edge.
  int outline_margin = 3;
};

struct LineArtFillReport {
  long closed_area = 0;  // paper pixels the cut gave to the character (enclosed or behind a gap)
};

// Stage 1: the cut. `ink` CV_8U, nonzero = ink (character); returns 0/255: the ink and the
// paper the cut gives to it. Only the ink's bounding box (one pixel wider) enters the graph;
// everything outside it is background. A frame with no ink returns all background.
cv::Mat fill_line_art(const cv::Mat& ink, const LineArtFillOptions& options = {},
                      LineArtFillReport* report = nullptr);

// How much of what the ink encloses is ink: |ink inside S| / |S|, S the largest region of the
// filled ink (fill_line_art). A line drawing's ink is a fraction of its silhouette (the
// drawings: 0.38-0.68); a cel's paint covers nearly all of it (the kid: 0.98-1). 1 for no ink.
double ink_coverage(const cv::Mat& ink, const LineArtFillOptions& options = {});

// Stage 2, after region selection: the silhouette grown by options.outline_margin pixels (a
// disc), so it lies outside the drawn line rather than on it. Returns 0/255.
cv::Mat grow_outline(const cv::Mat& mask, const LineArtFillOptions& options = {});

}  // namespace celkit::segment
