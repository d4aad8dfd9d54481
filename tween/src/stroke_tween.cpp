#include <celkit/tween/stroke_tween.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/tween/skeleton_fit.h>
#include <celkit/tween/stroke_deformation.h>

namespace celkit::tween {
namespace {

// Key B's skeleton before any correspondence: each bone moved by the motion its own strokes agree
// on (the matcher's global motion estimated on key A's strokes attached to that bone alone: their
// most similar, distinctive partners in key B, by RANSAC), the ends of one joint averaged. A bone
// whose strokes agree on none moves with the whole drawing.
Skeleton first_skeleton_b(const StrokeGraph& a, const StrokeGraph& b, const SkeletalOptions& skeletal,
                          const MatchingOptions& base, const cv::Matx23d& global_motion, const SimilarityTable& table) {
  std::vector<std::vector<int>> strokes_of_bone(skeletal.a.bones.size());
  for (const Stroke& s : a.strokes) {
    const Polyline line = stroke_polyline(s);
    const cv::Point2d middle = line[line.size() / 2];
    strokes_of_bone[bone_of_stroke(skeletal, s.id, middle)].push_back(s.id);
  }
  std::vector<std::vector<BoneCorrespondence>> ends(skeletal.a.bones.size());
  for (std::size_t k = 0; k < ends.size(); ++k) {
    MatchingOptions m = base;
    m.automatic = false, m.seeds.clear();
    for (std::size_t j = 0; j < ends.size(); ++j)
      if (j != k) m.removed_a.insert(m.removed_a.end(), strokes_of_bone[j].begin(), strokes_of_bone[j].end());
    const StrokeMatching own(a, b, m, table);
    const cv::Matx23d motion = own.global_motion_found() ? own.global_motion() : global_motion;
    const auto& bone = skeletal.a.bones[k];
    for (const auto& [s, p] : {std::pair{cv::Point2d(0, 0), skeletal.a.from(bone)}, std::pair{cv::Point2d(1, 0), skeletal.a.to(bone)}})
      ends[k].push_back({s, cv::Point2d(motion * cv::Vec3d(p.x, p.y, 1))});
  }
  return fit_skeleton(skeletal.a, ends, global_motion);
}

StrokeGraph validated(const StrokeGraph& g) {
  g.validate();
  return g;
}

// The smooth version of a stroke resampled to `count` vertices, with its thickness.
void correspondence_chain(const Stroke& s, bool reversed, int subdivision, int count, Polyline& line,
                          std::vector<double>& thickness) {
  Polyline p = stroke_polyline(s);
  std::vector<double> w = stroke_thickness(s);
  if (reversed) std::reverse(p.begin(), p.end()), std::reverse(w.begin(), w.end());
  p = subdivide(p, subdivision, &w);
  line = resample(p, count, &w, &thickness);
}

}  // namespace

CorrespondingPair corresponding_pair(const Stroke& a, const Stroke& b, bool reversed, double vertex_spacing,
                                     int subdivision) {
  const double longest = std::max(arc_length(stroke_polyline(a)), arc_length(stroke_polyline(b)));
  const int count = std::max(3, static_cast<int>(std::ceil(longest / vertex_spacing)) + 1);
  CorrespondingPair pair;
  correspondence_chain(a, false, subdivision, count, pair.a, pair.thickness_a);
  correspondence_chain(b, reversed, subdivision, count, pair.b, pair.thickness_b);
  return pair;
}

StrokeTween::StrokeTween(const StrokeGraph& a, const StrokeGraph& b, const TweenOptions& options)
    : a_(validated(a)), b_(validated(b)), options_(options) {
  if (a_.width != b_.width || a_.height != b_.height) {
    throw InputError("tween: the keys differ in size (" + std::to_string(a_.width) + "x" + std::to_string(a_.height) +
                     " and " + std::to_string(b_.width) + "x" + std::to_string(b_.height) + ")");
  }
  matching_ = std::make_unique<StrokeMatching>(a_, b_, options.matching);
  if (options.skeletal) match_by_skeleton(*options.skeletal);
  else build_pairs();
  build_motions();
}

// The skeleton carries key A's strokes to where key B should have them, and the matching runs
// again with its proximity measured there. Key B's skeleton, unless given, is fitted to the
// guided correspondence, which is then found again with it: kSkeletonMatchingRounds times. The
// fit starts from each bone's own motion (first_skeleton_b), from key A's skeleton moved with the
// whole drawing, and from key A's skeleton where it is; the start whose last matching costs least
// is kept. A limb's parallel lines agree by chance on a motion that turns them onto other lines,
// and the rounds do not recover from it (the jostc arm's forearm: its strokes take a quarter
// turn), while a limb that swings far needs its own motion to find its strokes at all.
void StrokeTween::match_by_skeleton(const SkeletalOptions& skeletal) {
  const auto corresponding = [&] {
    std::vector<CorrespondingStroke> strokes;
    for (const Pair& p : pairs_) strokes.push_back({p.a, &p.pa, &p.pb});
    return strokes;
  };
  const SimilarityTable table = matching_->similarities();  // the keys' strokes are the same each round
  const auto match_carried = [&](const SkeletalOptions& known) {
    MatchingOptions m = options_.matching;
    m.carry = [&known](int stroke, cv::Point2d p) { return carry_by_skeleton(known, stroke, p); };
    matching_ = std::make_unique<StrokeMatching>(a_, b_, m, table);
    build_pairs();
  };
  if (skeletal.b) {
    match_carried(skeletal);
    skeletal_.emplace(skeletal, corresponding(), matching_->global_motion(), &*skeletal.b);
    return;
  }
  std::vector<Skeleton> starts{first_skeleton_b(a_, b_, skeletal, options_.matching, matching_->global_motion(), table),
                              skeletal.a};
  if (matching_->global_motion_found()) {
    starts.push_back(skeletal.a);
    for (auto& j : starts.back().joints) j.position = cv::Point2d(matching_->global_motion() * cv::Vec3d(j.position.x, j.position.y, 1));
  }
  std::unique_ptr<StrokeMatching> best;
  Skeleton best_b;
  for (const Skeleton& start : starts) {
    SkeletalOptions known = skeletal;
    known.b = start;
    for (int round = 0; round < kSkeletonMatchingRounds; ++round) {
      match_carried(known);
      known.b = SkeletalInterpolation(skeletal, corresponding(), matching_->global_motion(), &*known.b).skeleton_b();
    }
    if (!best || matching_->cost() < best->cost()) best = std::move(matching_), best_b = *known.b;
  }
  matching_ = std::move(best);
  build_pairs();
  skeletal_.emplace(skeletal, corresponding(), matching_->global_motion(), &best_b);
}

// Sec. 3.3: equal vertex counts, spacing at most vertex_spacing on the longer stroke.
void StrokeTween::build_pairs() {
  pairs_.clear(), motions_.clear(), motion_of_nodes_.clear();
  for (const StrokeMatch& m : matching_->matches()) {
    Pair p;
    p.a = m.a, p.b = m.b;
    const Stroke &sa = a_.stroke(m.a), &sb = b_.stroke(m.b);
    CorrespondingPair resampled = corresponding_pair(sa, sb, m.reversed, options_.vertex_spacing, options_.subdivision);
    p.pa = std::move(resampled.a), p.pb = std::move(resampled.b);
    p.ta = std::move(resampled.thickness_a), p.tb = std::move(resampled.thickness_b);
    p.visible_a = !options_.hidden_a.count(m.a), p.visible_b = !options_.hidden_b.count(m.b);
    // The nodes each end moves between, in key A and key B.
    const int b_from = m.reversed ? sb.to : sb.from, b_to = m.reversed ? sb.from : sb.to;
    for (const auto& [na, nb] : {std::pair{sa.from, b_from}, std::pair{sa.to, b_to}}) {
      if (!motion_of_nodes_.count({na, nb})) {
        motion_of_nodes_[{na, nb}] = static_cast<int>(motions_.size());
        motions_.emplace_back();
      }
    }
    p.motion_from = motion_of_nodes_.at({sa.from, b_from});
    p.motion_to = motion_of_nodes_.at({sa.to, b_to});
    pairs_.push_back(std::move(p));
  }
}

void StrokeTween::build_motions() {
  // Sec. 3.4.1: per pair of corresponding nodes, its matched strokes (eq. 1) give the spiral.
  std::vector<std::vector<IncidentStroke>> incident(motions_.size());
  // A closed stroke's far end is its own start; its middle vertex gives the direction instead.
  for (const Pair& p : pairs_) {
    const double la = arc_length(p.pa), lb = arc_length(p.pb);
    const std::size_t mid = p.pa.size() / 2;
    if (p.motion_from == p.motion_to) {
      incident[p.motion_from].push_back({p.pa[mid], p.pb[mid], la, lb});
      continue;
    }
    incident[p.motion_from].push_back({p.pa.back(), p.pb.back(), la, lb});
    incident[p.motion_to].push_back({p.pa.front(), p.pb.front(), la, lb});
  }
  for (const auto& [nodes, index] : motion_of_nodes_) {
    const cv::Point2d start = a_.node(nodes.first).position, end = b_.node(nodes.second).position;
    motions_[index] = spiral_motion(start, end, incident[index]);
    if (options_.linear) motions_[index].linear = true;
  }
  for (const Polyline& guide : options_.trajectories) {
    if (guide.size() < 2 || motions_.empty()) continue;
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < motions_.size(); ++i) {
      const double d = cv::norm(motions_[i].start - guide.front());
      if (d < best) best = d, nearest = i;
    }
    motions_[nearest].path = retrofit_trajectory(guide, motions_[nearest].start, motions_[nearest].end);
  }
}

// Sec. 3.4.2 on one pair: intrinsic shape from A_t, fitted onto B_t, twisted to the tangents.
Polyline StrokeTween::inbetween(const Pair& p, double t) const {
  if (skeletal_) return skeletal_->stroke_at(static_cast<std::size_t>(&p - pairs_.data()), t);
  const cv::Point2d start = motions_[p.motion_from].at(t), end = motions_[p.motion_to].at(t);
  if (options_.linear) {
    Polyline out(p.pa.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = (1 - t) * p.pa[i] + t * p.pb[i];
    out.front() = start, out.back() = end;
    return out;
  }
  if (p.motion_from == p.motion_to)
    return deform_closed_stroke(p.pa, p.pb, t, start, motions_[p.motion_from].start, motions_[p.motion_from].end);
  return deform_stroke(p.pa, p.pb, t, start, end);
}

StrokeGraph StrokeTween::at(double t, bool held_strokes) const { return traced(t, held_strokes).graph; }

TracedInbetween StrokeTween::traced(double t, bool held_strokes) const {
  TracedInbetween out{blank_inbetween(a_, b_, t, "tween"), {}};  // drawn as the keys are drawn, their looks blended
  // Node and stroke ids: key A's for matched and held-A strokes, key B's shifted past them.
  int shift = 0, stroke_shift = 0;
  for (const auto& n : a_.nodes) shift = std::max(shift, n.id + 1);
  for (const auto& s : a_.strokes) stroke_shift = std::max(stroke_shift, s.id + 1);
  std::map<int, cv::Point2d> nodes;
  const auto add = [&](int id, int from, int to, std::vector<StrokeVertex> points, StrokeOrigin origin) {
    out.graph.strokes.push_back({id, from, to, std::move(points)});
    out.origins.push_back(std::move(origin));
  };
  const auto vertices = [](const Polyline& line, const std::vector<double>& w) {
    std::vector<StrokeVertex> v;
    for (std::size_t i = 0; i < line.size(); ++i) v.push_back({line[i], w[i]});
    return v;
  };
  for (const Pair& p : pairs_) {
    if (!(t < 0.5 ? p.visible_a : p.visible_b)) continue;
    const Polyline line = inbetween(p, t);
    std::vector<double> w(line.size());
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = (1 - t) * p.ta[i] + t * p.tb[i];
    const Stroke& sa = a_.stroke(p.a);
    nodes[sa.from] = line.front(), nodes[sa.to] = line.back();
    add(sa.id, sa.from, sa.to, vertices(line, w), {vertices(p.pa, p.ta), vertices(p.pb, p.tb)});
  }
  const StrokeGraph& held = t < 0.5 ? a_ : b_;
  const std::set<int>& hidden = t < 0.5 ? options_.hidden_a : options_.hidden_b;
  const int offset = t < 0.5 ? 0 : shift;
  for (const Stroke& s : held.strokes) {
    if (!held_strokes) break;
    if ((t < 0.5 ? matching_->match_of_a(s.id) : matching_->match_of_b(s.id)) || hidden.count(s.id)) continue;
    for (int id : {s.from, s.to})
      if (!nodes.count(id + offset)) nodes[id + offset] = held.node(id).position;
    StrokeOrigin origin;
    (t < 0.5 ? origin.in_a : origin.in_b) = s.points;
    add(s.id + (t < 0.5 ? 0 : stroke_shift), s.from + offset, s.to + offset, s.points, std::move(origin));
  }
  for (const auto& [id, position] : nodes) out.graph.nodes.push_back({id, position, {}});
  // Sorting the nodes' incident lists leaves the strokes, and so their origins, in order.
  out.graph.order_strokes_ccw();
  return out;
}

std::vector<Polyline> StrokeTween::trajectories(int samples) const {
  std::vector<Polyline> out;
  const std::size_t moving = skeletal_ ? skeletal_->skeleton_a().joints.size() : motions_.size();
  for (std::size_t k = 0; k < moving; ++k) {
    Polyline path;
    for (int i = 0; i < samples; ++i) {
      const double t = static_cast<double>(i) / (samples - 1);
      path.push_back(skeletal_ ? skeletal_->skeleton_at(t).joints[k].position : motions_[k].at(t));
    }
    if (cv::norm(path.back() - path.front()) >= 0.5) out.push_back(std::move(path));
  }
  for (const Pair& p : pairs_) {
    Polyline path;
    for (int i = 0; i < samples; ++i) path.push_back(inbetween(p, static_cast<double>(i) / (samples - 1))[p.pa.size() / 2]);
    if (cv::norm(path.back() - path.front()) >= 0.5) out.push_back(std::move(path));
  }
  return out;
}

}  // namespace celkit::tween
