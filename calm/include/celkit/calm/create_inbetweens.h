#pragma once
// Algorithm 1 of Noris et al. (CreateInbetweens), used by both passes: frame 1 is carried by
// the motion field onto frame 2 (Sec. 3.3.1), its strokes are matched with frame 2's there
// (Sec. 3.3.2), and each pair of the *undeformed* strokes is interpolated by BetweenIT's stroke
// interpolation (Sec. 3.3.3; tween/): its ends move along logarithmic spirals, its shape is
// interpolated intrinsically, fitted between the ends and warped to the end tangents.
//
// The strokes of a sketch are not connected, so each pair moves on its own: the spiral of each
// end is the one its own stroke's turn and scale give (BetweenIT eq. 1 with one incident
// stroke). A stroke without a counterpart (it appears or disappears), and the part of a stroke
// that no pair covers (one matched only in part), shrinks away to its middle, or grows from it,
// carried by the motion field: no stroke pops in or out, which in a sequence of inbetweens would
// be a jump at t = 1/2. No ink is drawn twice at t = 0 or t = 1 for want of a partner.
#include <vector>

#include <celkit/calm/hausdorff_matching.h>
#include <celkit/calm/motion_extraction.h>
#include <celkit/core/polyline.h>
#include <celkit/core/stroke_graph.h>
#include <celkit/tween/spiral_motion.h>

namespace celkit::calm {

struct InbetweenOptions {
  MotionOptions motion;
  MatchingLimits matching;
  double vertex_spacing = 2.0;  // px between corresponding vertices (BetweenIT Sec. 3.3), at most
  int subdivision = 2;          // Chaikin rounds for each stroke's smooth version
};

class CreateInbetweens {
 public:
  // Extracts the motion and matches the strokes. Throws InputError if the frames are invalid or
  // differ in size.
  CreateInbetweens(const StrokeGraph& frame_1, const StrokeGraph& frame_2, const InbetweenOptions& options = {});

  // F_t for t in [0, 1]: every pair interpolated, and the unmatched strokes of both frames, each
  // drawn over (1 - t) or t of its length. A stroke graph of the frames' size whose strokes do
  // not share nodes.
  StrokeGraph at(double t) const;

  const std::vector<StrokeCorrespondence>& correspondences() const { return correspondences_; }
  const MotionField& motion() const { return motion_; }

 private:
  struct Pair {
    Polyline a, b;                          // resampled to one count, b oriented like a
    std::vector<double> thickness_a, thickness_b;
    tween::SpiralMotion start, end;              // of the two ends; one node's for a closed pair
    bool closed = false;
  };
  StrokeGraph frame_1_, frame_2_;
  MotionField motion_;
  std::vector<StrokeCorrespondence> correspondences_;
  std::vector<Pair> pairs_;
  std::vector<Stroke> unmatched_1_, unmatched_2_;  // what no pair covers, of each frame
};

}  // namespace celkit::calm
