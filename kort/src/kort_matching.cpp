#include <celkit/kort/kort_matching.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <deque>
#include <map>

#include <opencv2/core.hpp>
#include <tbb/parallel_for.h>

#include <celkit/core/error.h>
#include <celkit/kort/shot_motion.h>

namespace celkit::kort {
namespace {

std::string point_text(cv::Point2d p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.1f, %.1f)", p.x, p.y);
  return text;
}

ChainGraph checked_graph(const StrokeGraph& g, const std::vector<std::vector<int>>& groups, const char* key,
                         const KortOptions& o) {
  std::vector<Chain> chains = group_stroke_chains(g, o.grouping);
  if (chains.size() > kMaxKortChains) {
    throw InputError((*key == 'A' ? o.key_a : o.key_b) + ": " + std::to_string(chains.size()) + " stroke chains, more than the " +
                     std::to_string(kMaxKortChains) + " Kort's matcher takes");
  }
  for (const auto& group : groups) {
    for (int id : group) {
      if (id < 0 || static_cast<std::size_t>(id) >= chains.size()) {
        throw InputError(o.source + ": groups: key " + key + " has no chain " + std::to_string(id) + " (its chains are 0.." +
                         std::to_string(static_cast<long>(chains.size()) - 1) + ")");
      }
    }
  }
  return ChainGraph(std::move(chains), cv::Size(g.width, g.height), groups, o.grouping);
}

// The quadratic Bezier's middle control point that fits the drawn path best (least squares at
// its chord-length parameters, ends fixed); the midpoint for a path of two points.
cv::Point2d fitted_control(const Polyline& path) {
  const std::vector<double> arc = arc_lengths(path);
  const cv::Point2d p = path.front(), q = path.back();
  cv::Point2d sum(0, 0);
  double weight = 0;
  for (std::size_t j = 1; j + 1 < path.size(); ++j) {
    const double u = arc[j] / arc.back(), b = 2 * (1 - u) * u;
    sum += b * (path[j] - (1 - u) * (1 - u) * p - u * u * q), weight += b * b;
  }
  return weight > 1e-12 ? sum / weight : 0.5 * (p + q);
}

std::size_t nearest_chain(const ChainGraph& g, cv::Point2d p, double* s) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < g.size(); ++c) {
    double sc = 0;
    const double d = distance_to_chain(g.chains()[c], p, &sc);
    if (d < best_d) best_d = d, best = c, *s = sc;
  }
  return best;
}

// How far apart the boxes of the pair's chains are, a's carried into key B (0 if they overlap).
double box_gap(const ChainPair& p) {
  const auto box = [](const Polyline& points) {
    cv::Point2d lo = points.front(), hi = lo;
    for (const cv::Point2d& q : points) lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)}, hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    return std::pair{lo, hi};
  };
  const auto [alo, ahi] = box(p.a().points);
  const auto [lo, hi] = box({p.carry(alo), p.carry(ahi), p.carry({alo.x, ahi.y}), p.carry({ahi.x, alo.y})});
  const auto [blo, bhi] = box(p.b().points);
  const double dx = std::max({0.0, blo.x - hi.x, lo.x - bhi.x}), dy = std::max({0.0, blo.y - hi.y, lo.y - bhi.y});
  return std::hypot(dx, dy);
}

std::uint64_t pair_seed(std::uint64_t seed, std::size_t a, std::size_t x) {
  return seed * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(a) << 32 | static_cast<std::uint64_t>(x));
}

}  // namespace

KortMatching::KortMatching(const StrokeGraph& a, const StrokeGraph& b, const KortOptions& o) {
  graphs_a_.push_back(checked_graph(a, o.groups_a, "A", o));
  graphs_b_.push_back(checked_graph(b, o.groups_b, "B", o));
  const double diagonal = std::hypot(a.width, a.height);
  report_.residual_motion_px = residual_motion(ga(), gb(), o.motion_quantile);
  report_.translation_unit = o.translation_scale.value_or(std::clamp(o.motion_factor * report_.residual_motion_px / diagonal,
                                                                     o.min_translation_scale, o.max_translation_scale));
  scale_ = report_.translation_unit * diagonal, min_scale_ = o.min_translation_scale_px;
  add_user_paths(o);
  match_round(o);
  remove_paths(o);
  // Kort's "restart the matching ... only the strokes still unassigned" (Sec. 4), on what the
  // round before left: its unassigned chains and the uncovered stretches of its matches (a line
  // that one key draws as one chain and the other as two), while a round still matches some.
  for (std::size_t found = matches_.size(); round_ + 1 < static_cast<std::size_t>(o.rounds);) {
    std::vector<Chain> left_a = leftovers(true), left_b = leftovers(false);
    if (left_a.empty() || left_b.empty()) break;
    for (std::size_t k = 0; k < left_a.size(); ++k) left_a[k].id = static_cast<int>(k);
    for (std::size_t k = 0; k < left_b.size(); ++k) left_b[k].id = static_cast<int>(k);
    graphs_a_.emplace_back(std::move(left_a), cv::Size(a.width, a.height), std::vector<std::vector<int>>{}, o.grouping);
    graphs_b_.emplace_back(std::move(left_b), cv::Size(b.width, b.height), std::vector<std::vector<int>>{}, o.grouping);
    ++round_;
    match_round(o);
    if (matches_.size() == found) break;
    found = matches_.size();
  }
  unpartnered_a_ = leftovers(true), unpartnered_b_ = leftovers(false);
  report_.rounds = round_ + 1;
}

// One round of Sec. 5.3-5.5 on the current round's graphs: the rules, the configurations of the
// pairs worth it, and the assignment; the user's paths in the first round only.
void KortMatching::match_round(const KortOptions& o) {
  // The motion between every pair of frames (the drawings' and the closed chains'), once.
  std::vector<cv::Matx22d> motions((ga().size() + 1) * (gb().size() + 1), cv::Matx22d::eye());
  for (int fa = -1; fa < static_cast<int>(ga().size()); ++fa)
    for (int fb = -1; fb < static_cast<int>(gb().size()); ++fb)
      if ((fa < 0 || ga().closed(static_cast<std::size_t>(fa))) && (fb < 0 || gb().closed(static_cast<std::size_t>(fb))))
        motions[static_cast<std::size_t>(fa + 1) * (gb().size() + 1) + static_cast<std::size_t>(fb + 1)] = frame_motion(ga().frame_at(fa), gb().frame_at(fb));
  motions_.push_back(std::move(motions));
  const RuleSet rules = [&] {
    try {
      return RuleSet(ga(), gb(), o.rules_off);
    } catch (const InputError& e) {
      throw InputError(o.source + ": " + e.what());
    }
  }();
  SearchOptions search = o.search;
  search.weights.uncovered = 2 * o.unassigned_cost;
  UserPaths user;
  if (round_ == 0)
    for (const auto& [chains, path] : user_paths_) user[chains].push_back(path);

  AssignmentProblem problem;
  problem.m = ga().size(), problem.n = gb().size(), problem.unassigned = o.unassigned_cost;
  for (const auto& [chains, paths] : user) problem.fixed.push_back(chains);
  const std::vector<char> worth = worth_optimising(initial_costs(rules, search, user, o), o);
  std::map<std::size_t, Configuration> configuration = optimise(worth, search, user, o, problem.cost);

  problem.compatible = [&rules](std::size_t i, std::size_t x, std::size_t j, std::size_t y) { return rules.compatible(i, x, j, y); };
  problem.related.resize(problem.m);
  for (std::size_t i = 0; i < problem.m; ++i)
    for (std::size_t j = 0; j < problem.m; ++j)
      if (i != j && (ga().above(i, j) || ga().above(j, i) || ga().included(i, j) || ga().included(j, i) || ga().share_group(i, j)))
        problem.related[i].push_back(j);
  const Assignment chosen = metropolis_assignment(problem, {o.seed, o.sweeps});
  const Assignment exact = hungarian_assignment(problem);
  if (round_ == 0) {
    report_.metropolis_cost = assignment_cost(problem, chosen), report_.hungarian_cost = assignment_cost(problem, exact);
    report_.hungarian_incompatible = incompatible_pairs(problem, exact);
  }
  for (std::size_t i = 0; i < problem.m; ++i) {
    if (round_ == 0) {
      report_.metropolis_matched += chosen[i] >= 0, report_.hungarian_matched += exact[i] >= 0;
      report_.agreeing += chosen[i] >= 0 && chosen[i] == exact[i];
    }
    if (round_ > 0) report_.later_rounds_matched += chosen[i] >= 0;
    if (chosen[i] < 0) continue;
    const std::size_t x = static_cast<std::size_t>(chosen[i]);
    matches_.push_back({i, x, configuration.at(i * problem.n + x), problem.at(i, x), user.count({i, x}) > 0, round_});
  }
}

// The current round's chains of key A (or B) without a partner: the unassigned ones and the
// stretches of open chains that their matches leave uncovered.
std::vector<Chain> KortMatching::leftovers(bool key_a) const {
  constexpr double kMinPiece = 1e-3;
  const ChainGraph& g = key_a ? ga() : gb();
  std::vector<char> matched(g.size(), 0);
  std::vector<Chain> out;
  for (const ChainMatch& m : matches_) {
    if (m.round != round_) continue;
    matched[key_a ? m.a : m.b] = 1;
    const ChainPair p = pair(m);
    if (p.a().closed || p.b().closed) continue;
    const auto& x = m.configuration;
    double from = x.paths.front().alpha, to = x.paths.back().alpha;
    if (!key_a) {
      const double b0 = p.chain_b(x, x.paths.front().beta), b1 = p.chain_b(x, x.paths.back().beta);
      from = std::min(b0, b1), to = std::max(b0, b1);
    }
    const Chain& c = key_a ? p.a() : p.b();
    if (from > kMinPiece) out.push_back(chain_piece(c, 0, from));
    if (to < 1 - kMinPiece) out.push_back(chain_piece(c, to, 1));
  }
  for (std::size_t c = 0; c < g.size(); ++c)
    if (!matched[c]) out.push_back(g.chains()[c]);
  return out;
}

// Sec. 5.4's initial configurations on the pairs worth it (row-major, kForbidden for the rest; a
// user's pair -1): a gap between the chains' boxes or a ratio of lengths that alone costs more
// than leaving both chains out rules a pair out.
std::vector<double> KortMatching::initial_costs(const RuleSet& rules, const SearchOptions& search, const UserPaths& user,
                                                const KortOptions& o) {
  const std::size_t m = ga().size(), n = gb().size();
  std::vector<double> initial(m * n, kForbidden);
  const double limit = 2 * o.unassigned_cost;
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t x = 0; x < n; ++x) (rules.allowed(i, x) || user.count({i, x}) ? report_.allowed : report_.forbidden)++;
  tbb::parallel_for(std::size_t{0}, m, [&](std::size_t i) {
    for (std::size_t x = 0; x < n; ++x) {
      const bool by_user = user.count({i, x}) > 0;
      if (!rules.allowed(i, x) && !by_user) continue;
      const ChainPair p = chain_pair(i, x, round_);
      const double gap = box_gap(p);
      const double ratio = std::log((gb().chains()[x].length() + 1) / (ga().chains()[i].length() + 1));
      if (!by_user && (search.weights.translation * gap * gap / (p.scale() * p.scale()) > limit || ratio * ratio > limit)) continue;
      initial[i * n + x] = by_user ? -1.0 : best_initial(p, search).cost;
    }
  });
  return initial;
}

// Each chain's `candidates` lowest initial costs, of either key.
std::vector<char> KortMatching::worth_optimising(const std::vector<double>& initial, const KortOptions& o) const {
  const std::size_t m = ga().size(), n = gb().size();
  const double limit = 2 * o.unassigned_cost;
  std::vector<char> worth(m * n, 0);
  const auto keep_best = [&](std::size_t count, std::size_t stride_outer, std::size_t stride_inner, std::size_t inner) {
    for (std::size_t k = 0; k < count; ++k) {
      std::vector<std::pair<double, std::size_t>> row;
      for (std::size_t j = 0; j < inner; ++j) {
        const std::size_t cell = k * stride_outer + j * stride_inner;
        if (initial[cell] < limit) row.push_back({initial[cell], cell});
      }
      std::sort(row.begin(), row.end());
      for (std::size_t r = 0; r < row.size() && static_cast<int>(r) < o.candidates; ++r) worth[row[r].second] = 1;
    }
  };
  keep_best(m, n, 1, n);
  keep_best(n, 1, n, m);
  return worth;
}

// Sec. 5.4.4 on every pair worth it, each seeded by the pair itself (so the order they run in,
// in parallel, does not matter). Fills `cost` (row-major) and returns the configurations.
std::map<std::size_t, Configuration> KortMatching::optimise(const std::vector<char>& worth, const SearchOptions& search,
                                                            const UserPaths& user, const KortOptions& o,
                                                            std::vector<double>& cost) {
  const std::size_t n = gb().size();
  std::vector<std::size_t> cells;
  for (std::size_t cell = 0; cell < worth.size(); ++cell)
    if (worth[cell]) cells.push_back(cell);
  std::vector<Fit> fits(cells.size());
  tbb::parallel_for(std::size_t{0}, cells.size(), [&](std::size_t k) {
    const std::size_t i = cells[k] / n, x = cells[k] % n;
    std::mt19937_64 random(pair_seed(o.seed, i, x));
    const auto u = user.find({i, x});
    fits[k] = best_configuration(chain_pair(i, x, round_), search, random, u == user.end() ? std::vector<UserPath>{} : u->second);
  });
  report_.optimised += cells.size();
  cost.assign(worth.size(), kForbidden);
  std::map<std::size_t, Configuration> configuration;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (!std::isfinite(fits[k].cost)) continue;
    cost[cells[k]] = fits[k].cost;
    configuration[cells[k]] = std::move(fits[k].configuration);
  }
  return configuration;
}

// Sec. 4: each drawn path joins the chains nearest its ends; a later path that names either
// chain with another partner replaces the earlier ones.
void KortMatching::add_user_paths(const KortOptions& o) {
  for (std::size_t k = 0; k < o.paths.size(); ++k) {
    const Polyline& path = o.paths[k];
    if (path.size() < 2) {
      throw InputError(o.source + ": paths[" + std::to_string(k) + "]: a path needs at least 2 points, it has " +
                       std::to_string(path.size()));
    }
    if (ga().size() == 0 || gb().size() == 0) throw InputError(o.source + ": paths: a key has no chains to join");
    UserPath u;
    const std::size_t i = nearest_chain(ga(), path.front(), &u.s_a), x = nearest_chain(gb(), path.back(), &u.s_b);
    u.control = fitted_control(path);
    std::erase_if(user_paths_, [&](const auto& e) { return (e.first.first == i) != (e.first.second == x); });
    user_paths_.push_back({{i, x}, u});
  }
}

void KortMatching::remove_paths(const KortOptions& o) {
  for (std::size_t k = 0; k < o.remove_paths.size(); ++k) {
    const cv::Point2d q = o.remove_paths[k];
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_match = 0, best_path = 0;
    for (std::size_t mi = 0; mi < matches_.size(); ++mi) {
      const ChainPair p = pair(matches_[mi]);
      for (std::size_t i = 0; i < matches_[mi].configuration.paths.size(); ++i) {
        for (int j = 0; j <= 16; ++j) {
          const double d = cv::norm(p.path(matches_[mi].configuration, i, j / 16.0) - q);
          if (d < best) best = d, best_match = mi, best_path = i;
        }
      }
    }
    if (best > o.remove_reach_px) {
      throw InputError(o.source + ": remove_paths[" + std::to_string(k) + "]: no animation path passes within " +
                       std::to_string(static_cast<int>(o.remove_reach_px)) + " px of " + point_text(q));
    }
    auto& paths = matches_[best_match].configuration.paths;
    // A chain's ends always carry a path: removing one of them removes the match.
    if (best_path == 0 || best_path + 1 == paths.size()) matches_.erase(matches_.begin() + static_cast<long>(best_match));
    else paths.erase(paths.begin() + static_cast<long>(best_path));
  }
}

ChainPair KortMatching::pair(const ChainMatch& m) const { return chain_pair(m.a, m.b, m.round); }

// Translation is measured in the drawing's scale, or for chains shorter than that in their own
// length (at least min_translation_scale_px): a small mark that moves further than its own size
// is another mark.
ChainPair KortMatching::chain_pair(std::size_t a, std::size_t b, std::size_t round) const {
  const ChainGraph &g1 = graphs_a_[round], &g2 = graphs_b_[round];
  const Chain &ca = g1.chains()[a], &cb = g2.chains()[b];
  const double scale = std::min(scale_, std::max(min_scale_, 0.5 * (ca.length() + cb.length())));
  const std::size_t fa = static_cast<std::size_t>(g1.frame_index(a) + 1), fb = static_cast<std::size_t>(g2.frame_index(b) + 1);
  return ChainPair(ca, cb, g1.frame(a), g2.frame(b), motions_[round][fa * (g2.size() + 1) + fb], scale);
}

std::optional<std::size_t> KortMatching::match_of_a(std::size_t chain) const {
  for (std::size_t k = 0; k < matches_.size(); ++k)
    if (matches_[k].round == 0 && matches_[k].a == chain) return k;
  return std::nullopt;
}

std::optional<std::size_t> KortMatching::match_of_b(std::size_t chain) const {
  for (std::size_t k = 0; k < matches_.size(); ++k)
    if (matches_[k].round == 0 && matches_[k].b == chain) return k;
  return std::nullopt;
}

std::optional<int> KortMatching::partner_of_stroke(int stroke_a) const {
  std::map<int, double> votes;
  for (const ChainMatch& m : matches_) {
    const ChainPair p = pair(m);
    const Chain& c = p.a();
    for (std::size_t j = 0; j + 1 < c.points.size(); ++j) {
      if (c.segment_stroke[j] != stroke_a || c.length() <= 0) continue;
      const double s = 0.5 * (c.arc[j] + c.arc[j + 1]) / c.length(), alpha = p.oriented_a(m.configuration, s);
      if (alpha < m.configuration.paths.front().alpha || alpha > m.configuration.paths.back().alpha) continue;  // uncovered
      const int partner = p.b().stroke_at(p.chain_b(m.configuration, p.map(m.configuration, alpha)));
      if (partner >= 0) votes[partner] += c.arc[j + 1] - c.arc[j];
    }
  }
  if (votes.empty()) return std::nullopt;
  return std::max_element(votes.begin(), votes.end(), [](const auto& l, const auto& r) { return l.second < r.second; })->first;
}

}  // namespace celkit::kort
