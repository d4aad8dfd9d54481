#pragma once
// Kort's inbetweens (Sec. 5.6): every matched chain drawn at time t through the Coons
// transformation between its neighbouring animation paths (configuration.h), its width
// interpolated along the mapping; its visible pieces (the strokes, not the invisible joins) are
// the strokes of the inbetween, key A's pieces before t = 1/2 and key B's from it.
// Unassigned chains, and the stretches of matched open chains that their configuration leaves
// uncovered (configuration.h), either hold (key A's up to t < 1/2, key B's from t = 1/2, as BetweenIT's
// unmatched strokes do) or fade (key A's thin out to nothing as t goes to 1, key B's grow from
// nothing: width times 1 - t and t), by option. With `linear` every path is straight (its
// control point halfway), which makes the Coons transformation the linear interpolation on the
// same correspondence: the baseline.
//
// With a skeleton (TweenMaker, tween/skeletal_interpolation.h), the matched chains move by
// skeletal interpolation instead, on Kort's correspondence: each chain's samples along key A and
// their partners along key B (the configuration's mapping m) are the corresponding vertices, cut
// into runs at key A's stroke boundaries so that the edits' "attach" (by key A stroke id) apply.
// Key B's skeleton, if not given, is fitted to them from the drawings' frames' motion.
#include <optional>
#include <vector>

#include <celkit/core/key_ink.h>
#include <celkit/core/stroke_graph.h>
#include <celkit/kort/kort_matching.h>
#include <celkit/tween/skeletal_interpolation.h>

namespace celkit::kort {

enum class Unassigned { hold, fade };

struct KortTweenOptions {
  KortOptions matching;
  bool linear = false;
  Unassigned unassigned = Unassigned::hold;
  double vertex_spacing = 2.0;  // px between the inbetween's vertices along the longer chain
  std::optional<tween::SkeletalOptions> skeletal;  // paths by skeletal interpolation
};

class KortTween {
 public:
  // Throws InputError if the keys differ in size, and as KortMatching does.
  KortTween(const StrokeGraph& a, const StrokeGraph& b, const KortTweenOptions& options = {});

  StrokeGraph at(double t) const;
  // The same inbetween with each stroke's origin in the keys (core/key_ink.h): a matched
  // chain's corresponding points in both keys, an unassigned chain's own points in its key.
  TracedInbetween traced(double t) const;
  // Every animation path, sampled at `samples` times (the onion sheet's green lines).
  std::vector<Polyline> trajectories(int samples = 24) const;

  const KortMatching& matching() const { return matching_; }
  const StrokeGraph& key_a() const { return a_; }
  const StrokeGraph& key_b() const { return b_; }
  // With a skeleton: the interpolation, and the key A stroke of each of its runs (its strokes).
  const tween::SkeletalInterpolation* skeletal() const { return skeletal_ ? &*skeletal_ : nullptr; }
  const std::vector<int>& skeletal_run_strokes() const { return run_strokes_; }

 private:
  // One match's samples: oriented parameters along chain A (the same at every t), and with a
  // skeleton the runs of skeletal_ that cover them, in order, each sharing its first sample
  // with the run before.
  struct Samples {
    std::vector<double> s;
    std::vector<std::size_t> runs;
  };
  void sample_matches();
  void attach_skeleton(const tween::SkeletalOptions& options);
  Polyline skeletal_points(const Samples& samples, double t) const;

  StrokeGraph a_, b_;
  KortTweenOptions options_;
  KortMatching matching_;
  std::vector<Samples> samples_;  // per match
  std::optional<tween::SkeletalInterpolation> skeletal_;
  std::vector<int> run_strokes_;
};

}  // namespace celkit::kort
