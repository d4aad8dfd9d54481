#pragma once
// Stroke correspondence for sketchy frames (Noris et al. Sec. 3.3.2): after frame 1 has been
// carried by the motion field onto frame 2, two strokes correspond as well as
// h(s1, s2) * h(s2, s1) is small, h(A, B) = max over a in A of min over b in B of |a - b| being
// the directed Hausdorff distance between their vertices. The paper finds it more robust than
// shape measures on sketches, which lack structure.
#include <vector>

#include <celkit/core/polyline.h>
#include <celkit/core/stroke_graph.h>

namespace celkit::calm {

// h(A, B) over the points of A and B. Both non-empty.
double directed_hausdorff(const Polyline& a, const Polyline& b);

// h(a, b) * h(b, a), px^2.
double correspondence_measure(const Polyline& a, const Polyline& b);

// Sketch strokes rarely break where their partners do: one stroke of frame 1 may lie along a part
// of a longer stroke of frame 2. A correspondence is therefore between stretches: the whole of
// the stroke whose best partner the other is, and the part of that partner between the points
// nearest the stroke's two ends. Positions along a stroke are vertex index plus fraction.
struct StrokeCorrespondence {
  int a = 0, b = 0;                  // stroke ids in frame 1 and frame 2
  double a_from = 0, a_to = 0;       // a's stretch, a_from < a_to
  double b_from = 0, b_to = 0;       // b's, running backwards when b_from > b_to
  double measure = 0;                // h h between the two stretches (frame 1 deformed), px^2
};

struct MatchingLimits {
  // A pair whose stretches are further apart than this (the square root of their measure) is no
  // correspondence: the stroke has no counterpart (it appears or disappears) and shrinks away
  // or grows in place (create_inbetweens.h) instead of flying across the frame.
  double max_distance = 8.0;    // px
  double sample_spacing = 1.0;  // px between the points the distances are taken on, at most
};

// Every stroke of `deformed_1` (frame 1 carried by the motion; the same strokes and vertex
// counts as frame 1) with its best stroke of `frame_2`, and every stroke of frame 2 with its best
// of frame 1: the union, each pair of strokes once. So at t = 0 every stroke of frame 1 is drawn,
// and at t = 1 every stroke of frame 2, save those with no partner within the limit.
std::vector<StrokeCorrespondence> match_strokes(const StrokeGraph& deformed_1, const StrokeGraph& frame_2,
                                                const MatchingLimits& limits = {});

}  // namespace celkit::calm
