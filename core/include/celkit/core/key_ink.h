#pragma once
// An inbetween drawn with its keys' own ink: each stroke of the inbetween carries, vertex for
// vertex, where it lies in key A and in key B, and every pixel near the stroke takes the grey that
// the scans hold at the corresponding place - a morph of the two scans along the strokes'
// correspondence (in the manner of Beier & Neely's feature-based morphing, with the strokes as
// the features). Where the keys are scans, the inbetween then keeps the drawing's own line
// weight, pressure, antialiasing and darkness, which no redraw of its strokes reproduces.
//
// A pixel belongs to a stroke's band when it lies within half the stroke's width plus
// kKeyInkHaloPx of a segment (the scan's soft edge). Its offset from the nearest point of the
// segment is carried into each key's frame of the same segment: the same offset along and across
// the line, the part inside the line scaled by the key's width over the inbetween's, the part
// beyond the edge kept. The grey there is read from each key at the nearest pixel (white past
// the image: a bilinear read would spread a faint edge by a pixel); the stroke's grey is the
// keys' blend by t (one key's alone for a stroke from one key only). Each pixel belongs to the
// nearest stroke's band; past every band, white.
//
// Each key's centreline was traced on its own and lies off its ink by its own error, a fraction
// of a pixel that would show as a doubled edge in the blend. So before a stroke is drawn from
// both keys, the keys' ink along its band is registered: the shift delta between them (key A's
// samples moved by t delta, key B's by -(1 - t) delta) whose greys differ least in the squared
// sum over the band, the best whole pixel within kMaxRegistrationPx, then the best half-pixel
// step about it, none unless it does better than none.
//
// A correspondence can be wrong where the keys hardly differ: a hatch matched to its neighbour
// in a grid, a strand of hair to the next. Along such a match the keys' ink disagrees, while
// where each key drew the stroke the two keys agree, because nothing moved. The keys'
// disagreement is measured both ways, as the sum of their greys' differences over the ink they
// hold: along the registered correspondence, and at the stroke's own pixels in each key (the
// mean over its place in A and its place in B). Where the keys agree better in place, the
// stroke's pixels in either key take the cross-dissolve of the two keys, (1 - t) A + t B at that
// pixel: for the strokes whose match the scans contradict, the morph falls back to the dissolve,
// which is exact wherever nothing moves. A stroke that moved has no ink in the other key where it
// lay, so it never falls back.
#include <vector>

#include <opencv2/core/mat.hpp>

#include <celkit/core/stroke_graph.h>

namespace celkit {

inline constexpr double kKeyInkHaloPx = 2.0;
inline constexpr int kMaxRegistrationPx = 2;

// Where one stroke of an inbetween lies in the keys: a vertex (position and width) per vertex of
// the stroke, or none where the stroke has no part in that key (a held stroke of the other key).
struct StrokeOrigin {
  std::vector<StrokeVertex> in_a, in_b;
};

// An inbetween with its strokes' origins, one per stroke of `graph` in its order; or none at all
// where they are not known (a tween through a drawn breakdown key).
struct TracedInbetween {
  StrokeGraph graph;
  std::vector<StrokeOrigin> origins;
};

// The inbetween at t drawn with the ink of key_a and key_b (any celkit images of the graph's
// size; line_art_grey), dark on white, CV_8U. Without origins, the strokes drawn as their keys
// look (render_line_art). Throws InputError if an image's size differs from the graph's, and
// std::invalid_argument if the origins do not fit the strokes.
cv::Mat draw_with_key_ink(const TracedInbetween& inbetween, const cv::Mat& key_a, const cv::Mat& key_b, double t);

}  // namespace celkit
