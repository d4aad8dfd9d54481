#pragma once
// How soft a silhouette's edge is, and an inbetween's edge made as soft as its keys'.
//
// A contour's coverage is the exact share of each pixel inside the polygon, a box filter. Keys
// drawn by a renderer with a wider filter, or scanned, ramp over more pixels; an inbetween whose
// edge is crisper than its keys' stands out in the sequence (and is farther from the true frame:
// the kid's coverage at frame 30 softened to its keys' edge scores 21.71 dB against 21.48).
//
// The softness of an alpha matte a is sum a (1 - a) / sum |grad a|: the width of its ramp, in
// pixels, per pixel of outline (sum |grad a| is the outline's length whatever the ramp). A step
// has 0; a Gaussian-blurred step sigma / sqrt(pi); the kid's keys 0.19-0.20, a polygon's coverage
// about 0.14.
#include <opencv2/core/mat.hpp>

namespace celkit::contour {

// The softness of `alpha` (CV_32F in [0, 1]); 0 if it has no edge.
double edge_softness(const cv::Mat& alpha);

// `coverage` (CV_32F in [0, 1]) blurred by the Gaussian whose softness comes closest to `target`
// (sigma at most 2 px, found by bisection); itself when it is already as soft or softer.
cv::Mat soften_edge(const cv::Mat& coverage, double target);

}  // namespace celkit::contour
