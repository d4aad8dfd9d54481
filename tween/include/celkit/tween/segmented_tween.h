#pragma once
// The whole of `celkit tween` on two keys with their guidance (BetweenIT Sec. 4): the edits
// applied to the keys (salient points split strokes, occlusion strokes added with their hidden
// pieces), matching restricted and seeded as the edits say, trajectories set, and with a
// breakdown key the strokes it matches on both sides interpolated through it - key A to the
// breakdown over [0, t_b], the breakdown to key B over [t_b, 1] - and every other stroke from
// key A to key B directly.
#include <memory>

#include <celkit/core/stroke_graph.h>
#include <celkit/tween/stroke_tween.h>
#include <celkit/tween/tween_edits.h>

namespace celkit::tween {

class SegmentedTween {
 public:
  // `breakdown`, if given, is the key drawn at edits.breakdown_t. Throws InputError for edits
  // that do not fit the keys.
  SegmentedTween(StrokeGraph a, StrokeGraph b, const TweenOptions& options = {}, const TweenEdits& edits = {},
                 const StrokeGraph* breakdown = nullptr);

  StrokeGraph at(double t) const;
  // With the strokes' origins in the keys (StrokeTween::traced); through a breakdown key, which
  // has no scan, without them.
  TracedInbetween traced(double t) const;
  std::vector<Polyline> trajectories() const;

  const StrokeGraph& key_a() const { return direct_->key_a(); }  // as edited
  const StrokeGraph& key_b() const { return direct_->key_b(); }
  const StrokeTween& direct() const { return *direct_; }

 private:
  double breakdown_t_ = 0;
  std::unique_ptr<StrokeTween> direct_, to_breakdown_, from_breakdown_;
};

}  // namespace celkit::tween
