#include <celkit/tween/correspondence_tracing.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stack>
#include <string>
#include <utility>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>

namespace celkit::tween {
namespace {

constexpr double kMaxScale = 2.0;       // a global motion scales the drawing by less than this, either way,
constexpr double kMaxTurn = CV_PI / 2;  // and turns it by less than this

std::map<int, std::size_t> index_of_strokes(const StrokeGraph& g) {
  std::map<int, std::size_t> out;
  for (std::size_t i = 0; i < g.strokes.size(); ++i) out[g.strokes[i].id] = i;
  return out;
}

bool inside_lasso(const Stroke& s, const std::vector<cv::Point2f>& lasso) {
  std::size_t in = 0;
  for (const auto& p : s.points) in += cv::pointPolygonTest(lasso, cv::Point2f(p.position), false) >= 0;
  return 2 * in >= s.points.size();
}

}  // namespace

StrokeMatching::StrokeMatching(const StrokeGraph& a, const StrokeGraph& b, const MatchingOptions& options,
                               SimilarityTable same_keys)
    : a_(a), b_(b), options_(options), similarity_(std::move(same_keys)) {
  match_a_.assign(a.strokes.size(), -1), match_b_.assign(b.strokes.size(), -1);
  for (const auto& s : a.strokes) shapes_a_.push_back(stroke_shape(stroke_polyline(s)));
  for (const auto& s : b.strokes) shapes_b_.push_back(stroke_shape(stroke_polyline(s)));
  placed_a_ = shapes_a_;
  allowed_a_.assign(a.strokes.size(), true), allowed_b_.assign(b.strokes.size(), true);
  index_a_ = index_of_strokes(a), index_b_ = index_of_strokes(b);
  const auto &ia = index_a_, &ib = index_b_;
  for (int id : options.removed_a)
    if (ia.count(id)) allowed_a_[ia.at(id)] = false;
  for (int id : options.removed_b)
    if (ib.count(id)) allowed_b_[ib.at(id)] = false;
  if (options.lasso.size() >= 3) {
    std::vector<cv::Point2f> lasso(options.lasso.begin(), options.lasso.end());
    for (std::size_t i = 0; i < a.strokes.size(); ++i) allowed_a_[i] = allowed_a_[i] && inside_lasso(a.strokes[i], lasso);
    for (std::size_t i = 0; i < b.strokes.size(); ++i) allowed_b_[i] = allowed_b_[i] && inside_lasso(b.strokes[i], lasso);
  }
  if (!similarity_ || similarity_->size() != 2 * a.strokes.size() * b.strokes.size()) compute_similarities();
  if (options.proximity > 0) estimate_global_motion();
  if (options.carry) {
    for (std::size_t i = 0; i < a.strokes.size(); ++i) {
      placed_a_[i] = shapes_a_[i];
      for (auto& p : placed_a_[i].samples) p = options.carry(a.strokes[i].id, p);
    }
  }
  for (const auto& [sa, sb] : options.seeds) {
    if (!ia.count(sa)) throw InputError("tween: seed stroke " + std::to_string(sa) + " is not in key A");
    if (!ib.count(sb)) throw InputError("tween: seed stroke " + std::to_string(sb) + " is not in key B");
    trace(static_cast<int>(ia.at(sa)), static_cast<int>(ib.at(sb)));
  }
  if (!options.automatic) return;
  // Every allowed pair's error once, in both directions; then the best unmatched pair seeds a
  // traversal, until no pair below the threshold is left.
  struct Candidate {
    double error, apart;  // E, and the distance between the strokes' middles (ties: nearer first)
    int a, b;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < a.strokes.size(); ++i) {
    if (!allowed_a_[i]) continue;
    for (std::size_t j = 0; j < b.strokes.size(); ++j) {
      if (!allowed_b_[j]) continue;
      const double e = std::min(error(static_cast<int>(i), static_cast<int>(j), false),
                                error(static_cast<int>(i), static_cast<int>(j), true));
      const int mid = kShapeSamples / 2;
      const double apart = cv::norm(shapes_a_[i].samples[mid] - shapes_b_[j].samples[mid]);
      if (e < options.threshold) candidates.push_back({e, apart, static_cast<int>(i), static_cast<int>(j)});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return x.error != y.error ? x.error < y.error : x.apart < y.apart;
  });
  for (const Candidate& c : candidates)
    if (match_a_[c.a] < 0 && match_b_[c.b] < 0) trace(c.a, c.b);
}

// The paper's E of every allowed pair, both ways, once: the global motion, the automatic seeds
// and the tracing all read it. E >= (E_L / (La + Lb))^2, so pairs whose lengths alone rule
// them out are left at infinity.
void StrokeMatching::compute_similarities() {
  const std::size_t na = shapes_a_.size(), nb = shapes_b_.size();
  auto table = std::make_shared<std::vector<double>>(2 * na * nb, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < na; ++i) {
    if (!allowed_a_[i]) continue;
    for (std::size_t j = 0; j < nb; ++j) {
      if (!allowed_b_[j]) continue;
      const double el = (shapes_a_[i].length - shapes_b_[j].length) / (shapes_a_[i].length + shapes_b_[j].length);
      if (el * el >= options_.threshold) continue;
      for (const bool reversed : {false, true})
        (*table)[2 * (i * nb + j) + reversed] = stroke_similarity(shapes_a_[i], shapes_b_[j], reversed);
    }
  }
  similarity_ = std::move(table);
}

double StrokeMatching::similarity(int sa, int sb, bool reversed) const {
  return (*similarity_)[2 * (static_cast<std::size_t>(sa) * shapes_b_.size() + static_cast<std::size_t>(sb)) + reversed];
}

// Pairs that are each other's most similar stroke by the paper's E, and clearly similar
// (E < T_E / 4), vote with their samples for the similarity transform from A to B; RANSAC keeps
// the consistent ones. The keys are taken as unmoved with fewer than two such pairs, or where the
// transform scales the drawing by more than 2 either way or turns it by more than a quarter
// turn: two keys of one character are drawn at about one size and way up, and such a transform
// is look-alike pairs agreeing by chance (symmetric strokes matched reversed give a half turn).
// On the jostc arm that turns (keys 2-0 and 2-2) RANSAC's best shrank the drawing to 0.22, or,
// with a speck less in key A, turned it by 169 degrees; carried by either, key A's strokes
// matched the wrong ones of B. (Its share of the votes, 14 %, is no test: the car's squash 4-0
// to 4-2 gets 14 % too, at a scale of 1.12 and a turn of 1 degree, and matches better for it.)
void StrokeMatching::estimate_global_motion() {
  const std::size_t na = shapes_a_.size(), nb = shapes_b_.size();
  std::vector<int> best_b(na, -1), best_a(nb, -1);
  std::vector<double> e_b(na, 1e300), e_a(nb, 1e300);
  std::vector<bool> flip(na, false);
  for (std::size_t i = 0; i < na; ++i) {
    if (!allowed_a_[i]) continue;
    for (std::size_t j = 0; j < nb; ++j) {
      if (!allowed_b_[j]) continue;
      const double el = (shapes_a_[i].length - shapes_b_[j].length) / (shapes_a_[i].length + shapes_b_[j].length);
      if (el * el >= options_.threshold / 4) continue;
      const double forward = similarity(static_cast<int>(i), static_cast<int>(j), false);
      const double backward = similarity(static_cast<int>(i), static_cast<int>(j), true);
      const double e = std::min(forward, backward);
      if (e < e_b[i]) e_b[i] = e, best_b[i] = static_cast<int>(j), flip[i] = backward < forward;
      if (e < e_a[j]) e_a[j] = e, best_a[j] = static_cast<int>(i);
    }
  }
  std::vector<cv::Point2f> from, to;
  int pairs = 0;
  for (std::size_t i = 0; i < na; ++i) {
    const int j = best_b[i];
    if (j < 0 || best_a[j] != static_cast<int>(i) || e_b[i] >= options_.threshold / 4) continue;
    ++pairs;
    for (int k = 0; k < kShapeSamples; ++k) {
      from.emplace_back(shapes_a_[i].samples[k]);
      to.emplace_back(shapes_b_[j].samples[flip[i] ? kShapeSamples - 1 - k : k]);
    }
  }
  if (pairs < 2) return;
  const double reach = std::max(3.0, 0.01 * std::hypot(a_.width, a_.height));  // px, an inlier's residual
  const cv::Mat m = cv::estimateAffinePartial2D(from, to, cv::noArray(), cv::RANSAC, reach);
  if (m.empty()) return;
  const double scale = std::hypot(m.at<double>(0, 0), m.at<double>(1, 0));
  const double turn = std::abs(std::atan2(m.at<double>(1, 0), m.at<double>(0, 0)));
  if (scale < 1 / kMaxScale || scale > kMaxScale || turn > kMaxTurn) return;
  global_motion_ = cv::Matx23d(m);
  global_motion_found_ = true;
  for (auto& shape : placed_a_)
    for (auto& p : shape.samples) p = global_motion_ * cv::Vec3d(p.x, p.y, 1);
}

double StrokeMatching::error(int sa, int sb, bool reversed) const {
  const double e = similarity(sa, sb, reversed);
  if (!std::isfinite(e)) return e;
  return options_.proximity > 0 ? e + options_.proximity * stroke_displacement(placed_a_[sa], shapes_b_[sb], reversed) : e;
}

bool StrokeMatching::try_match(int sa, int sb, bool reversed) {
  if (match_a_[sa] >= 0 || match_b_[sb] >= 0 || !allowed_a_[sa] || !allowed_b_[sb]) return false;
  const double e = error(sa, sb, reversed);
  if (e >= options_.threshold) return false;
  match_a_[sa] = match_b_[sb] = static_cast<int>(matches_.size());
  matches_.push_back({a_.strokes[sa].id, b_.strokes[sb].id, reversed, e});
  return true;
}

// Depth first from the seed: a matched pair makes its ends corresponding nodes; around each pair
// of corresponding nodes of equal degree, the strokes are paired in ccw order starting from the
// pair that led there.
void StrokeMatching::trace(int seed_a, int seed_b) {
  const bool forward = error(seed_a, seed_b, false) <= error(seed_a, seed_b, true);
  if (!try_match(seed_a, seed_b, !forward)) return;
  ++traversals_;
  const auto &sa_index = index_a_, &sb_index = index_b_;
  struct Visit {
    int node_a, node_b, via_a, via_b;  // node ids, stroke indices
  };
  std::stack<Visit> todo;
  const auto push_ends = [&](int sa, int sb, bool reversed) {
    const Stroke &x = a_.strokes[sa], &y = b_.strokes[sb];
    todo.push({x.from, reversed ? y.to : y.from, sa, sb});
    todo.push({x.to, reversed ? y.from : y.to, sa, sb});
  };
  push_ends(seed_a, seed_b, !forward);
  while (!todo.empty()) {
    const Visit v = todo.top();
    todo.pop();
    const StrokeNode &na = a_.node(v.node_a), &nb = b_.node(v.node_b);
    if (na.strokes.size() != nb.strokes.size() || na.strokes.size() < 2) continue;  // incompatible, or an end
    const int d = static_cast<int>(na.strokes.size());
    const auto pos_a = std::find(na.strokes.begin(), na.strokes.end(), a_.strokes[v.via_a].id);
    const auto pos_b = std::find(nb.strokes.begin(), nb.strokes.end(), b_.strokes[v.via_b].id);
    if (pos_a == na.strokes.end() || pos_b == nb.strokes.end()) continue;
    const int ia = static_cast<int>(pos_a - na.strokes.begin()), ib = static_cast<int>(pos_b - nb.strokes.begin());
    for (int k = 1; k < d; ++k) {
      const int ca = static_cast<int>(sa_index.at(na.strokes[(ia + k) % d]));
      const int cb = static_cast<int>(sb_index.at(nb.strokes[(ib + k) % d]));
      // Orientation: the stroke leaving na must correspond to the one leaving nb.
      const bool a_leaves = a_.strokes[ca].from == na.id, b_leaves = b_.strokes[cb].from == nb.id;
      const bool reversed = a_leaves != b_leaves;
      if (try_match(ca, cb, reversed)) push_ends(ca, cb, reversed);
    }
  }
}

double StrokeMatching::cost() const {
  double cost = 0;
  for (const StrokeMatch& m : matches_) cost += m.error;
  for (std::size_t i = 0; i < match_a_.size(); ++i) cost += allowed_a_[i] && match_a_[i] < 0 ? 0.5 * options_.threshold : 0;
  for (std::size_t j = 0; j < match_b_.size(); ++j) cost += allowed_b_[j] && match_b_[j] < 0 ? 0.5 * options_.threshold : 0;
  return cost;
}

std::optional<StrokeMatch> StrokeMatching::match_of_a(int stroke_a) const {
  const auto it = index_a_.find(stroke_a);
  if (it == index_a_.end() || match_a_[it->second] < 0) return std::nullopt;
  return matches_[static_cast<std::size_t>(match_a_[it->second])];
}

std::optional<StrokeMatch> StrokeMatching::match_of_b(int stroke_b) const {
  const auto it = index_b_.find(stroke_b);
  if (it == index_b_.end() || match_b_[it->second] < 0) return std::nullopt;
  return matches_[static_cast<std::size_t>(match_b_[it->second])];
}

}  // namespace celkit::tween
