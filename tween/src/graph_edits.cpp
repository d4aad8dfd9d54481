#include <celkit/tween/graph_edits.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/core/segment_crossing.h>

namespace celkit::tween {
namespace {

int next_node_id(const StrokeGraph& g) {
  int id = 0;
  for (const auto& n : g.nodes) id = std::max(id, n.id + 1);
  return id;
}

int next_stroke_id(const StrokeGraph& g) {
  int id = 0;
  for (const auto& s : g.strokes) id = std::max(id, s.id + 1);
  return id;
}

// Where p-p2 crosses q-q2 inside p-p2 (not at its ends): the fraction along p-p2.
std::optional<double> crossing(cv::Point2d p, cv::Point2d p2, cv::Point2d q, cv::Point2d q2) {
  const auto c = segment_crossing(p, p2, q, q2);
  if (!c || c->along_first <= 1e-9 || c->along_first >= 1 - 1e-9) return std::nullopt;
  return c->along_first;
}

bool touches(const Stroke& s, int node) { return s.from == node || s.to == node; }

// After `first` (from `first_from`) was split into itself and `second` (to `second_to`), the
// chain that held `first` holds both, in its order along the line.
void keep_chain_through_split(StrokeGraph& g, int first, int first_from, int second, int second_to) {
  for (StrokeChain& c : g.chains) {
    const auto at = std::find(c.strokes.begin(), c.strokes.end(), first);
    if (at == c.strokes.end()) continue;
    const bool after_is_second_side = at + 1 != c.strokes.end() && touches(g.stroke(*(at + 1)), second_to);
    const bool before_is_first_side = at != c.strokes.begin() && touches(g.stroke(*(at - 1)), first_from);
    const bool forward = after_is_second_side || before_is_first_side || c.strokes.size() == 1;
    c.strokes.insert(forward ? at + 1 : at, second);
    return;
  }
}

}  // namespace

int split_stroke(StrokeGraph& g, cv::Point2d point) {
  double best = std::numeric_limits<double>::infinity();
  std::size_t stroke = 0, vertex = 0;
  for (std::size_t s = 0; s < g.strokes.size(); ++s)
    for (std::size_t i = 1; i + 1 < g.strokes[s].points.size(); ++i)
      if (const double d = cv::norm(g.strokes[s].points[i].position - point); d < best) best = d, stroke = s, vertex = i;
  if (best > kSalientReach) {
    throw InputError("tween: salient point (" + std::to_string(point.x) + ", " + std::to_string(point.y) +
                     ") is not within " + std::to_string(kSalientReach) + " px of a stroke's inner vertex");
  }
  const int node = next_node_id(g);
  Stroke second;
  second.id = next_stroke_id(g);
  Stroke& first = g.strokes[stroke];
  const int first_id = first.id, first_from = first.from;
  second.from = node, second.to = first.to;
  second.points.assign(first.points.begin() + static_cast<long>(vertex), first.points.end());
  first.points.resize(vertex + 1);
  first.to = node;
  g.nodes.push_back({node, first.points.back().position, {}});
  const int second_id = second.id, second_to = second.to;
  g.strokes.push_back(std::move(second));
  keep_chain_through_split(g, first_id, first_from, second_id, second_to);
  g.order_strokes_ccw();
  return node;
}

std::vector<int> add_occlusion_stroke(StrokeGraph& g, const Polyline& points, const std::vector<bool>& visible) {
  CV_Assert(points.size() >= 2);
  // Cut positions along the polyline: (segment, fraction), sorted.
  std::vector<std::pair<std::size_t, double>> cuts;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    std::vector<double> here;
    for (const auto& s : g.strokes)
      for (std::size_t k = 0; k + 1 < s.points.size(); ++k)
        if (auto f = crossing(points[i], points[i + 1], s.points[k].position, s.points[k + 1].position)) here.push_back(*f);
    std::sort(here.begin(), here.end());
    for (double f : here) cuts.emplace_back(i, f);
  }
  const auto end_node = [&](cv::Point2d p) {
    for (const auto& n : g.nodes)
      if (cv::norm(n.position - p) <= kSnapToNode) return n.id;
    const int id = next_node_id(g);
    g.nodes.push_back({id, p, {}});
    return id;
  };
  const int first_node = end_node(points.front());
  std::vector<Polyline> pieces{{points.front()}};
  for (std::size_t i = 0, c = 0; i + 1 < points.size(); ++i) {
    for (; c < cuts.size() && cuts[c].first == i; ++c) {
      const cv::Point2d at = points[i] + cuts[c].second * (points[i + 1] - points[i]);
      pieces.back().push_back(at);
      pieces.push_back({at});
    }
    pieces.back().push_back(points[i + 1]);
  }
  const int last_node = end_node(points.back());
  // The drawing's typical line width for the new pieces.
  std::vector<double> widths;
  for (const auto& s : g.strokes)
    for (const auto& v : s.points) widths.push_back(v.thickness);
  double width = 1.0;
  if (!widths.empty()) {
    std::nth_element(widths.begin(), widths.begin() + static_cast<long>(widths.size() / 2), widths.end());
    width = widths[widths.size() / 2];
  }
  std::vector<int> hidden;
  int from = first_node;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    int to = last_node;
    if (k + 1 < pieces.size()) {
      to = next_node_id(g);
      g.nodes.push_back({to, pieces[k].back(), {}});
    }
    Stroke s;
    s.id = next_stroke_id(g), s.from = from, s.to = to;
    for (const auto& p : pieces[k]) s.points.push_back({p, width});
    const bool shown = k < visible.size() ? visible[k] : (k % 2 == 1);
    if (!shown) hidden.push_back(s.id);
    g.strokes.push_back(std::move(s));
    from = to;
  }
  g.order_strokes_ccw();
  return hidden;
}

StrokeGraph merge_graphs(const StrokeGraph& a, const StrokeGraph& b) {
  StrokeGraph out = a;
  const int node_shift = next_node_id(a), stroke_shift = next_stroke_id(a);
  for (auto n : b.nodes) n.id += node_shift, n.strokes.clear(), out.nodes.push_back(n);
  for (auto s : b.strokes) s.id += stroke_shift, s.from += node_shift, s.to += node_shift, out.strokes.push_back(s);
  int chain_shift = 0;
  for (const auto& c : a.chains) chain_shift = std::max(chain_shift, c.id + 1);
  for (auto c : b.chains) {
    c.id += chain_shift;
    for (int& s : c.strokes) s += stroke_shift;
    out.chains.push_back(std::move(c));
  }
  out.order_strokes_ccw();
  return out;
}

}  // namespace celkit::tween
