#include <celkit/kort/stroke_chains.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/vectorize/continuation.h>

namespace celkit::kort {
namespace {


// A chain's end: 0 its start, 1 its end.
struct End {
  std::size_t chain = 0;
  int side = 0;
};

// The arc lengths, and per bin of arc length the segment it starts in (segment_at's index).
void finish(Chain& c) {
  c.arc = arc_lengths(c.points);
  const std::size_t bins = c.points.size();
  c.bins.assign(bins, 0);
  std::size_t i = 0;
  for (std::size_t k = 0; k < bins; ++k) {
    const double target = c.length() * static_cast<double>(k) / static_cast<double>(bins);
    while (i + 2 < c.points.size() && c.arc[i + 1] <= target) ++i;
    c.bins[k] = static_cast<std::uint32_t>(i);
  }
}

// Appends a piece (points with widths) to c, joined to its last point by a segment of
// `joining_stroke` (-1 invisible), or sharing it when they coincide.
void append(Chain& c, const Polyline& points, const std::vector<double>& width, const std::vector<int>& segment_stroke,
            int joining_stroke) {
  const std::size_t first = !c.points.empty() && cv::norm(c.points.back() - points.front()) < 1e-9 ? 1 : 0;
  for (std::size_t i = first; i < points.size(); ++i) {
    if (!c.points.empty()) c.segment_stroke.push_back(i == 0 ? joining_stroke : segment_stroke[i - 1]);
    c.points.push_back(points[i]), c.width.push_back(width[i]);
  }
}

Chain reversed(const Chain& c) {
  Chain r = c;
  std::reverse(r.points.begin(), r.points.end());
  std::reverse(r.width.begin(), r.width.end());
  std::reverse(r.segment_stroke.begin(), r.segment_stroke.end());
  std::reverse(r.strokes.begin(), r.strokes.end());
  finish(r);
  return r;
}

// The graph's chain of strokes as a polyline, each stroke oriented to continue the last.
Chain chain_of_strokes(const StrokeGraph& graph, const StrokeChain& strokes) {
  Chain c;
  int node = 0;
  for (std::size_t k = 0; k < strokes.strokes.size(); ++k) {
    const Stroke& s = graph.stroke(strokes.strokes[k]);
    bool forward = true;
    if (k == 0 && strokes.strokes.size() > 1) {
      const Stroke& next = graph.stroke(strokes.strokes[1]);
      forward = s.to == next.from || s.to == next.to;
    } else if (k > 0) {
      forward = s.from == node;
    }
    Polyline p = stroke_polyline(s);
    std::vector<double> w = stroke_thickness(s);
    if (!forward) std::reverse(p.begin(), p.end()), std::reverse(w.begin(), w.end());
    node = forward ? s.to : s.from;
    append(c, p, w, std::vector<int>(p.size() - 1, s.id), s.id);
    c.strokes.push_back(s.id);
  }
  const Stroke& first = graph.stroke(strokes.strokes.front());
  const bool first_forward = strokes.strokes.size() == 1 || c.points.front() == stroke_polyline(first).front();
  c.closed = (first_forward ? first.from : first.to) == node;
  if (c.closed) c.points.back() = c.points.front();
  finish(c);
  return c;
}

// The direction in which the chain goes on past its end (side 1) or its start (side 0), taken
// over `reach` px of it.
cv::Point2d onward(const Chain& c, int side, double reach) {
  const double s = std::min(1.0, reach / std::max(c.length(), 1e-9));
  return side == 1 ? c.end() - c.at(1 - s) : c.start() - c.at(s);
}

// Where an open chain's end touches another chain's interior (a T-junction): the nearest such.
struct TJunction {
  End end;
  std::size_t on = 0;
};

std::vector<TJunction> t_junctions(const std::vector<Chain>& chains, const GroupingOptions& o) {
  std::vector<cv::Rect2d> box;
  for (const Chain& c : chains) box.push_back(cv::boundingRect(std::vector<cv::Point2f>(c.points.begin(), c.points.end())));
  std::vector<TJunction> found;
  for (std::size_t c = 0; c < chains.size(); ++c) {
    if (chains[c].closed) continue;
    for (int side : {0, 1}) {
      const cv::Point2d p = side ? chains[c].end() : chains[c].start();
      const double tol = std::max(o.touch_px, 0.75 * (side ? chains[c].width.back() : chains[c].width.front()));
      std::optional<std::size_t> best;
      double best_d = tol;
      for (std::size_t x = 0; x < chains.size(); ++x) {
        const cv::Rect2d near(box[x].x - tol, box[x].y - tol, box[x].width + 2 * tol, box[x].height + 2 * tol);
        if (x == c || !near.contains(p)) continue;
        double s = 0;
        const double d = distance_to_chain(chains[x], p, &s);
        const double margin = tol + 1;
        const bool interior = chains[x].closed || (s * chains[x].length() > margin && (1 - s) * chains[x].length() > margin);
        if (d <= best_d && interior) best_d = d, best = x;
      }
      if (best) found.push_back({{c, side}, *best});
    }
  }
  return found;
}

}  // namespace

std::size_t Chain::segment_at(double s, double* fraction) const {
  if (closed) s -= std::floor(s);
  const double target = std::clamp(s, 0.0, 1.0) * length();
  // The last segment that starts at or before target: from its bin, a few steps at most.
  const std::size_t bin = std::min(bins.size() - 1, static_cast<std::size_t>(std::clamp(s, 0.0, 1.0) * static_cast<double>(bins.size())));
  std::size_t i = bins[bin];
  while (i + 2 < points.size() && arc[i + 1] <= target) ++i;
  const double span = arc[i + 1] - arc[i];
  *fraction = span > 0 ? std::clamp((target - arc[i]) / span, 0.0, 1.0) : 0.0;
  return i;
}

cv::Point2d Chain::at(double s) const {
  double f = 0;
  const std::size_t i = segment_at(s, &f);
  return points[i] + f * (points[i + 1] - points[i]);
}

double Chain::width_at(double s) const {
  double f = 0;
  const std::size_t i = segment_at(s, &f);
  return width[i] + f * (width[i + 1] - width[i]);
}

int Chain::stroke_at(double s) const {
  double f = 0;
  return segment_stroke[segment_at(s, &f)];
}

Chain chain_piece(const Chain& c, double s0, double s1) {
  double f0 = 0, f1 = 0;
  const std::size_t i0 = c.segment_at(s0, &f0), i1 = c.segment_at(s1, &f1);
  Chain piece;
  piece.id = c.id, piece.strokes = c.strokes;
  piece.points.push_back(c.at(s0)), piece.width.push_back(c.width_at(s0));
  for (std::size_t v = i0 + 1; v <= i1; ++v) {
    piece.segment_stroke.push_back(c.segment_stroke[v - 1]);
    piece.points.push_back(c.points[v]), piece.width.push_back(c.width[v]);
  }
  piece.segment_stroke.push_back(c.segment_stroke[i1]);
  piece.points.push_back(c.at(s1)), piece.width.push_back(c.width_at(s1));
  finish(piece);
  return piece;
}

double distance_to_chain(const Chain& chain, cv::Point2d p, double* s) {
  double d = 0;
  const double position = nearest_position(chain.points, p, &d);
  if (s) {
    const std::size_t i = std::min(static_cast<std::size_t>(position), chain.points.size() - 2);
    const double along = chain.arc[i] + (position - i) * (chain.arc[i + 1] - chain.arc[i]);
    *s = chain.length() > 0 ? along / chain.length() : 0;
  }
  return d;
}

Chain make_chain(int id, const Polyline& points, double width, int stroke) {
  Chain c;
  c.id = id;
  c.points = points;
  c.width.assign(points.size(), width);
  c.segment_stroke.assign(points.size() - 1, stroke);
  c.strokes = {stroke};
  c.closed = points.size() > 2 && cv::norm(points.front() - points.back()) < 1e-9;
  finish(c);
  return c;
}

namespace {

using Links = std::vector<std::array<std::optional<End>, 2>>;

// Sec. 5.1's joins through occlusions, as links between chain ends: a chain with both ends on
// one chain is linked to itself (closed); two chains that each end once on one chain, facing each
// other across it, are linked there.
Links occlusion_links(const std::vector<Chain>& chains, const GroupingOptions& o) {
  Links link(chains.size());
  std::map<std::size_t, std::vector<End>> ends_on;  // chain -> the ends on it at T-junctions
  for (const TJunction& t : t_junctions(chains, o)) ends_on[t.on].push_back(t.end);
  for (const auto& [x, ends] : ends_on) {
    if (ends.size() != 2) continue;  // none to join, or ambiguous: left apart
    const auto [e1, e2] = std::pair{ends[0], ends[1]};
    if (e1.chain == e2.chain) {
      link[e1.chain][0] = End{e1.chain, 1}, link[e1.chain][1] = End{e1.chain, 0};
      continue;
    }
    if (link[e1.chain][e1.side] || link[e2.chain][e2.side]) continue;
    const Chain &c1 = chains[e1.chain], &c2 = chains[e2.chain];
    const cv::Point2d p1 = e1.side ? c1.end() : c1.start(), p2 = e2.side ? c2.end() : c2.start();
    const double reach1 = std::max(4.0, 2 * c1.width_at(e1.side)), reach2 = std::max(4.0, 2 * c2.width_at(e2.side));
    const double limit = o.max_facing_degrees * std::numbers::pi / 180;
    if (angle_between(onward(c1, e1.side, reach1), p2 - p1) > limit ||
        angle_between(onward(c2, e2.side, reach2), p1 - p2) > limit) continue;
    link[e1.chain][e1.side] = e2, link[e2.chain][e2.side] = e1;
  }
  return link;
}

// The run of linked chains through c0, from a free end (or round a cycle), as one chain.
Chain walk_links(const std::vector<Chain>& chains, const Links& link, std::size_t c0, std::vector<bool>& used) {
  End entry{c0, 0};  // entering chain c0 at its start; go back to a free end first
  for (std::size_t steps = 0; link[entry.chain][entry.side] && steps < chains.size(); ++steps) {
    const End prev = *link[entry.chain][entry.side];
    if (prev.chain == c0 && steps > 0) break;
    entry = {prev.chain, 1 - prev.side};
    if (entry.chain == c0) break;
  }
  Chain joined;
  bool cycle = false;
  for (End at = entry;;) {
    used[at.chain] = true;
    const Chain piece = at.side == 0 ? chains[at.chain] : reversed(chains[at.chain]);
    append(joined, piece.points, piece.width, piece.segment_stroke, -1);
    joined.strokes.insert(joined.strokes.end(), piece.strokes.begin(), piece.strokes.end());
    const auto next = link[at.chain][1 - at.side];
    if (!next) break;
    if (used[next->chain]) {
      cycle = next->chain == entry.chain && next->side == entry.side;
      break;
    }
    at = *next;
  }
  joined.closed = cycle || (chains[entry.chain].closed && joined.strokes.size() == chains[entry.chain].strokes.size());
  if (cycle && cv::norm(joined.points.back() - joined.points.front()) > 1e-9) {
    append(joined, {joined.points.front()}, {joined.width.front()}, {}, -1);
  }
  if (joined.closed) joined.points.back() = joined.points.front();
  finish(joined);
  return joined;
}

}  // namespace

std::vector<Chain> group_stroke_chains(const StrokeGraph& graph, const GroupingOptions& o) {
  const std::vector<StrokeChain> lines = graph.chains.empty() ? vectorize::chain_strokes(graph) : graph.chains;
  std::vector<Chain> chains;
  for (const StrokeChain& line : lines) chains.push_back(chain_of_strokes(graph, line));
  const Links link = occlusion_links(chains, o);
  std::vector<Chain> out;
  std::vector<bool> used(chains.size(), false);
  for (std::size_t c0 = 0; c0 < chains.size(); ++c0) {
    if (used[c0]) continue;
    out.push_back(walk_links(chains, link, c0, used));
    out.back().id = static_cast<int>(out.size()) - 1;
  }
  return out;
}

}  // namespace celkit::kort
