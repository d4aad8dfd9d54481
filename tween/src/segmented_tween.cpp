#include <celkit/tween/segmented_tween.h>

#include <set>

#include <celkit/core/error.h>
#include <celkit/tween/graph_edits.h>

namespace celkit::tween {

SegmentedTween::SegmentedTween(StrokeGraph a, StrokeGraph b, const TweenOptions& options, const TweenEdits& edits,
                               const StrokeGraph* breakdown) {
  TweenOptions o = options;
  for (const auto& s : edits.salient_points) split_stroke(a, s.a), split_stroke(b, s.b);
  for (const auto& occ : edits.occlusions) {
    for (int id : add_occlusion_stroke(occ.in_b ? b : a, occ.points, occ.visible)) (occ.in_b ? o.hidden_b : o.hidden_a).insert(id);
  }
  o.matching.seeds.insert(o.matching.seeds.end(), edits.seeds.begin(), edits.seeds.end());
  o.matching.removed_a.insert(o.matching.removed_a.end(), edits.remove_a.begin(), edits.remove_a.end());
  o.matching.removed_b.insert(o.matching.removed_b.end(), edits.remove_b.begin(), edits.remove_b.end());
  if (!edits.lasso.empty()) o.matching.lasso = edits.lasso;
  o.trajectories.insert(o.trajectories.end(), edits.trajectories.begin(), edits.trajectories.end());
  if (o.skeletal) o.skeletal->attach.insert(edits.attach.begin(), edits.attach.end());
  if (!breakdown) {
    direct_ = std::make_unique<StrokeTween>(a, b, o);
    return;
  }
  breakdown_t_ = edits.breakdown_t;
  // The chain A -> breakdown -> B: strokes matched on both sides go through the breakdown.
  TweenOptions plain = options;
  plain.skeletal.reset();
  const StrokeTween first(a, *breakdown, plain), second(*breakdown, b, plain);
  std::set<int> chain_a, chain_b, chain_d;
  for (const auto& m : first.matching().matches()) {
    if (const auto n = second.matching().match_of_a(m.b)) chain_a.insert(m.a), chain_d.insert(m.b), chain_b.insert(n->b);
  }
  TweenOptions to = plain, from = plain;
  to.hidden_a = o.hidden_a, from.hidden_b = o.hidden_b;  // occlusion pieces stay hidden on their way
  for (const auto& s : breakdown->strokes) {
    if (!chain_d.count(s.id)) to.matching.removed_b.push_back(s.id), from.matching.removed_a.push_back(s.id);
  }
  // With a skeleton: the breakdown's fitted from key A's, key B's (given or fitted) from it; the
  // sketched paths run from key A to key B and are not split.
  if (o.skeletal) to.skeletal = SkeletalOptions{o.skeletal->a, std::nullopt, o.skeletal->attach};
  to_breakdown_ = std::make_unique<StrokeTween>(a, *breakdown, to);
  if (o.skeletal) {
    Skeleton at_breakdown = to_breakdown_->skeletal()->skeleton_b();
    at_breakdown.paths.clear();
    from.skeletal = SkeletalOptions{at_breakdown, o.skeletal->b, {}};
  }
  from_breakdown_ = std::make_unique<StrokeTween>(*breakdown, b, from);
  // The direct tween neither matches nor draws what the breakdown carries.
  o.matching.removed_a.insert(o.matching.removed_a.end(), chain_a.begin(), chain_a.end());
  o.matching.removed_b.insert(o.matching.removed_b.end(), chain_b.begin(), chain_b.end());
  o.hidden_a.insert(chain_a.begin(), chain_a.end());
  o.hidden_b.insert(chain_b.begin(), chain_b.end());
  direct_ = std::make_unique<StrokeTween>(a, b, o);
}

TracedInbetween SegmentedTween::traced(double t) const {
  if (!to_breakdown_) return direct_->traced(t);
  return {at(t), {}};
}

StrokeGraph SegmentedTween::at(double t) const {
  if (!to_breakdown_) return direct_->at(t);
  const StrokeGraph through = t <= breakdown_t_ ? to_breakdown_->at(t / breakdown_t_, false)
                                                : from_breakdown_->at((t - breakdown_t_) / (1 - breakdown_t_), false);
  return merge_graphs(direct_->at(t), through);
}

std::vector<Polyline> SegmentedTween::trajectories() const {
  std::vector<Polyline> out = direct_->trajectories();
  if (to_breakdown_) {
    for (const auto* part : {to_breakdown_.get(), from_breakdown_.get()}) {
      const auto more = part->trajectories();
      out.insert(out.end(), more.begin(), more.end());
    }
  }
  return out;
}

}  // namespace celkit::tween
