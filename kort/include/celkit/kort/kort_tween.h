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
#include <vector>

#include <celkit/core/stroke_graph.h>
#include <celkit/kort/kort_matching.h>

namespace celkit::kort {

enum class Unassigned { hold, fade };

struct KortTweenOptions {
  KortOptions matching;
  bool linear = false;
  Unassigned unassigned = Unassigned::hold;
  double vertex_spacing = 2.0;  // px between the inbetween's vertices along the longer chain
};

class KortTween {
 public:
  // Throws InputError if the keys differ in size, and as KortMatching does.
  KortTween(const StrokeGraph& a, const StrokeGraph& b, const KortTweenOptions& options = {});

  StrokeGraph at(double t) const;
  // Every animation path, sampled at `samples` times (the onion sheet's green lines).
  std::vector<Polyline> trajectories(int samples = 24) const;

  const KortMatching& matching() const { return matching_; }
  const StrokeGraph& key_a() const { return a_; }
  const StrokeGraph& key_b() const { return b_; }

 private:
  StrokeGraph a_, b_;
  KortTweenOptions options_;
  KortMatching matching_;
};

}  // namespace celkit::kort
