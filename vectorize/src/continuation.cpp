#include <celkit/vectorize/continuation.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include <celkit/core/median.h>

namespace celkit::vectorize {
namespace {

// One end of a stroke: strokes[stroke], at its first vertex (at_start) or its last.
struct End {
  std::size_t stroke = 0;
  bool at_start = true;
  std::size_t key() const { return 2 * stroke + (at_start ? 0 : 1); }
};

// How a stroke leaves a node: its direction from the end to the vertex `reach` px along it, and
// its median width over that stretch.
struct Leaving {
  cv::Point2d direction;
  double width = 1;
};

Leaving leaving(const Stroke& s, bool at_start, double min_reach) {
  const std::size_t n = s.points.size();
  const auto at = [&](std::size_t k) -> const StrokeVertex& { return s.points[at_start ? k : n - 1 - k]; };
  const cv::Point2d origin = at(0).position;
  const double reach = std::max(min_reach, 2 * at(std::min<std::size_t>(1, n - 1)).thickness);
  std::vector<double> widths;
  for (std::size_t k = 0; k < n; ++k) {
    widths.push_back(at(k).thickness);
    if (cv::norm(at(k).position - origin) >= reach) break;
  }
  return {leaving_direction(s, at_start, reach), std::max(upper_median(std::move(widths)), 1e-6)};
}

// How far from straight a line through two ends would turn, degrees (0: straight on).
double turn_degrees(cv::Point2d a, cv::Point2d b) { return 180.0 - angle_between(a, b) * 180.0 / CV_PI; }

// partner[end.key()]: the end the line goes on through, or none.
using Partners = std::vector<std::optional<End>>;

void link(Partners& partner, End a, End b) {
  partner[a.key()] = b;
  partner[b.key()] = a;
}

// At a junction, the straightest acceptable pairs first, each end used once.
void pair_at_junction(const StrokeGraph& g, const std::vector<End>& ends, const ContinuationOptions& o, Partners& partner) {
  std::vector<Leaving> out;
  for (const End& e : ends) out.push_back(leaving(g.strokes[e.stroke], e.at_start, o.min_reach_px));
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < ends.size(); ++i)
    for (std::size_t j = i + 1; j < ends.size(); ++j) {
      const double turn = turn_degrees(out[i].direction, out[j].direction);
      const double ratio = std::max(out[i].width, out[j].width) / std::min(out[i].width, out[j].width);
      if (turn <= o.max_turn_degrees && ratio <= o.max_width_ratio) pairs.emplace_back(turn, i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> used(ends.size(), false);
  for (const auto& [turn, i, j] : pairs) {
    if (used[i] || used[j]) continue;
    used[i] = used[j] = true;
    link(partner, ends[i], ends[j]);
  }
}

// The strokes from `from`'s other end onwards, following partners, until the line ends or
// comes back to a stroke already in `seen`.
std::vector<std::size_t> follow(const Partners& partner, End from, std::set<std::size_t>& seen) {
  std::vector<std::size_t> line;
  for (std::optional<End> next = partner[End{from.stroke, !from.at_start}.key()]; next && !seen.count(next->stroke);
       next = partner[End{next->stroke, !next->at_start}.key()]) {
    seen.insert(next->stroke);
    line.push_back(next->stroke);
  }
  return line;
}

}  // namespace

std::vector<StrokeChain> chain_strokes(const StrokeGraph& g, const ContinuationOptions& o) {
  std::map<int, std::vector<End>> at_node;
  for (std::size_t i = 0; i < g.strokes.size(); ++i) {
    at_node[g.strokes[i].from].push_back({i, true});
    at_node[g.strokes[i].to].push_back({i, false});
  }
  Partners partner(2 * g.strokes.size());
  for (const auto& [node, ends] : at_node) {
    if (ends.size() == 2)
      link(partner, ends[0], ends[1]);
    else if (ends.size() >= 3)
      pair_at_junction(g, ends, o, partner);
  }
  std::vector<StrokeChain> chains;
  std::vector<bool> chained(g.strokes.size(), false);
  for (std::size_t i = 0; i < g.strokes.size(); ++i) {
    if (chained[i]) continue;
    std::set<std::size_t> seen{i};
    std::vector<std::size_t> back = follow(partner, End{i, false}, seen);  // through its start
    const std::vector<std::size_t> ahead = follow(partner, End{i, true}, seen);  // through its end
    std::reverse(back.begin(), back.end());
    back.push_back(i);
    back.insert(back.end(), ahead.begin(), ahead.end());
    StrokeChain chain{static_cast<int>(chains.size()), {}};
    for (std::size_t k : back) {
      chained[k] = true;
      chain.strokes.push_back(g.strokes[k].id);
    }
    chains.push_back(std::move(chain));
  }
  return chains;
}

}  // namespace celkit::vectorize
