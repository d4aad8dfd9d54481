#pragma once
// Two vector keys to vector inbetweens (BetweenIT Sec. 3): the strokes matched by correspondence
// tracing (Sec. 3.2), their smooth versions resampled to equal vertex counts (Sec. 3.3), and per
// inbetween the composite interpolation of Sec. 3.4 - the endpoints moved along logarithmic
// spirals, each stroke rebuilt from its interpolated intrinsic shape, fitted between its moved
// endpoints and warped to the interpolated end tangents.
//
// Strokes without a match are held from the nearer key: key A's up to t < 1/2, key B's from
// t >= 1/2 (so every stroke of the drawing is in the inbetween, and a pop shows where matching
// failed). Hidden strokes (occlusion guide substrokes, Sec. 4) take part but are not drawn.
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include <celkit/core/key_ink.h>
#include <celkit/core/stroke_graph.h>
#include <celkit/tween/correspondence_tracing.h>
#include <celkit/tween/skeletal_interpolation.h>
#include <celkit/tween/spiral_motion.h>

namespace celkit::tween {

// With a skeleton, the matching runs this many more times, guided by the skeleton's motion.
inline constexpr int kSkeletonMatchingRounds = 2;

struct TweenOptions {
  MatchingOptions matching;
  double vertex_spacing = 2.0;  // px between corresponding vertices (Sec. 3.3), at most
  int subdivision = 2;          // Chaikin rounds for the smooth version of each stroke
  bool linear = false;          // the baseline: every vertex on a straight line, same correspondence
  // Trajectory guides (Sec. 4): the node of key A nearest the guide's first point follows the
  // guide, retrofit to its two key positions.
  std::vector<Polyline> trajectories;
  std::set<int> hidden_a, hidden_b;  // stroke ids present for matching but never drawn
  // Skeletal interpolation (TweenMaker) instead of spirals: the matched strokes moved by the
  // skeleton, on the same correspondence.
  std::optional<SkeletalOptions> skeletal;
};

// Sec. 3.3 on one pair of corresponding strokes: their smooth versions (`subdivision` Chaikin
// rounds) resampled to one vertex count, at most `vertex_spacing` px apart on the longer, with
// their thicknesses; b's reversed when it runs the other way.
struct CorrespondingPair {
  Polyline a, b;
  std::vector<double> thickness_a, thickness_b;
};
CorrespondingPair corresponding_pair(const Stroke& a, const Stroke& b, bool reversed, double vertex_spacing,
                                     int subdivision);

class StrokeTween {
 public:
  // Throws InputError if a graph is invalid or the keys differ in size.
  StrokeTween(const StrokeGraph& a, const StrokeGraph& b, const TweenOptions& options = {});

  // The inbetween at t in [0, 1] as a stroke graph of the keys' size; with `held` false, only
  // the matched strokes.
  StrokeGraph at(double t, bool held = true) const;
  // The same inbetween with each stroke's origin in the keys (core/key_ink.h): a matched stroke's
  // corresponding vertices in both, a held stroke's own vertices in its key.
  TracedInbetween traced(double t, bool held = true) const;

  // The paths of every moving node (with a skeleton: of every moving joint) and of every matched
  // stroke's middle vertex, sampled at `samples` times from 0 to 1 (BetweenIT Fig. 7, right).
  std::vector<Polyline> trajectories(int samples = 24) const;

  const StrokeMatching& matching() const { return *matching_; }
  const StrokeGraph& key_a() const { return a_; }
  const StrokeGraph& key_b() const { return b_; }
  // The skeleton and its attachments when options.skeletal is set, else null.
  const SkeletalInterpolation* skeletal() const { return skeletal_ ? &*skeletal_ : nullptr; }

 private:
  struct Pair {
    int a = 0, b = 0;              // stroke ids
    Polyline pa, pb;                // resampled smooth versions, pb oriented like pa
    std::vector<double> ta, tb;     // thickness per vertex
    int motion_from = 0, motion_to = 0;  // indices into motions_
    bool visible_a = true, visible_b = true;
  };
  void build_pairs();
  void build_motions();
  void match_by_skeleton(const SkeletalOptions& skeletal);
  Polyline inbetween(const Pair& pair, double t) const;

  StrokeGraph a_, b_;
  TweenOptions options_;
  std::unique_ptr<StrokeMatching> matching_;
  std::vector<Pair> pairs_;
  std::vector<SpiralMotion> motions_;
  std::map<std::pair<int, int>, int> motion_of_nodes_;  // (node in A, node in B) -> motions_ index
  std::optional<SkeletalInterpolation> skeletal_;        // its strokes are pairs_, in order
};

}  // namespace celkit::tween
