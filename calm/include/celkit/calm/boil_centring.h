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
// the fit is the mean displacement; at the sequence's ends, where the window is one-sided, the
// slope takes up the motion.
#include <vector>

#include <celkit/calm/motion_extraction.h>
#include <celkit/core/stroke_graph.h>

namespace celkit::calm {

// The weights c_j with a = sum_j c_j d(tau_j) for the least-squares line through the
// displacements at `taus` (the first row of its solution operator). Throws InputError for fewer
// than two distinct taus.
std::vector<double> centring_weights(const std::vector<double>& taus);

// Frame k of `frames` carried by the fitted displacement at tau = 0, over the frames within
// `radius` of it. Returned as it is when fewer than three frames are in reach (radius 0: the
// paper's choice).
StrokeGraph centre_on_boil(const std::vector<StrokeGraph>& frames, int k, int radius, const MotionOptions& motion = {});

}  // namespace celkit::calm
