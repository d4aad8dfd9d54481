#pragma once
// Centring a representative frame on its boil: celkit's addition to Noris et al. Sec. 3.2.
// The paper keeps the representative frames as drawn, so their own noise stays in the noise-free
// sequence: every interval's inbetweens lean towards the boil of the two frames that bound it,
// and at 100 % the animation is still a drawing's width or two away from the clean drawing.
//
// Here each representative frame k is first carried to where its strokes are without its own
// noise. The motion from frame k to every frame k + tau within `radius` is extracted
// (motion_extraction.h), and each point's displacement d(tau) is fitted by a line a + b tau,
// d(0) = 0 included: over a few frames the motion is about uniform and the boil zero-mean, so
// the fit's value at tau = 0, a, is the point's noise-free place. In a window symmetric about k
// the fit is the mean displacement. Near the sequence's ends the window slides to stay 2 radius
// + 1 frames long, one-sided at the ends themselves, and the slope takes up the motion (a fit to
// only the frames within the radius measured worse there: 0.329 / 2.217 against 0.322 / 2.202
// noise / fidelity at 100 % on kid sketchy).
//
// The motion field is smooth, but a sketch's strokes are each drawn a little apart: the field
// carries a vertex to about where its line is in frame j, off by that stroke's own offset. So a
// stroke's interior vertex is displaced onto the nearest point of frame j's strokes, where one
// lies within `snap_px` of where the field carries it (the strokes' ends, and the nodes, go by
// the field, so that strokes meeting at a node stay met).
//
// The line weight boils as well: a redrawn line is heavier in one frame, lighter in the next, and
// a heavy pass reads a pixel or more wider. Each vertex takes the median of the thicknesses the
// frames' strokes have where it is carried (within 3 px; its own among them), so that the
// occasional heavy or light pass is an outlier rather than a share of the weight. On kid sketchy
// (61 frames, 100 %) the median measured 0.271 / 2.035 noise / fidelity, the mean 0.267 / 2.092,
// and each frame's own weight 0.306 / 2.148 (eval calm; fidelity counts every pixel under 0.99
// as ink, so a wider line is farther from the clean drawing).
#include <utility>
#include <vector>

#include <celkit/calm/motion_extraction.h>
#include <celkit/core/stroke_graph.h>

namespace celkit::calm {

// The frames the fit of frame k takes, first and last: the 2 radius + 1 frames about k, slid
// inside the sequence, or the whole sequence if it is shorter.
std::pair<int, int> centring_window(int frame_count, int k, int radius);

// The weights c_j with a = sum_j c_j d(tau_j) for the least-squares line through the
// displacements at `taus` (the first row of its solution operator). Throws InputError for fewer
// than two distinct taus.
std::vector<double> centring_weights(const std::vector<double>& taus);

// Frame k of `frames` carried by the fitted displacement at tau = 0, each vertex at the median
// thickness, over the frames within `radius` of it. Returned as it is when fewer than three
// frames are in reach (radius 0: the paper's choice). The snap reaches past a boil's per-stroke offsets (1-2 px) but stays under
// the spacing of neighbouring lines; 0 moves every vertex by the field alone.
StrokeGraph centre_on_boil(const std::vector<StrokeGraph>& frames, int k, int radius, const MotionOptions& motion = {},
                           double snap_px = 3.0);

}  // namespace celkit::calm
