#pragma once
// Drawings built from polylines for the Kort tests: every polyline a stroke, ends that coincide
// one node, a polyline that ends where it starts a closed stroke.
#include <cmath>
#include <functional>
#include <vector>

#include <celkit/core/stroke_graph.h>
#include <celkit/kort/chain_graph.h>
#include <celkit/kort/stroke_chains.h>

namespace celkit::kort::drawings {

inline Polyline circle(cv::Point2d centre, double r, int n = 32) {
  Polyline p;
  for (int i = 0; i <= n; ++i) p.push_back(centre + r * cv::Point2d(std::cos(2 * CV_PI * i / n), std::sin(2 * CV_PI * i / n)));
  p.back() = p.front();
  return p;
}

inline Polyline line(cv::Point2d from, cv::Point2d to, int n = 16) {
  Polyline p;
  for (int i = 0; i <= n; ++i) p.push_back(from + (to - from) * (static_cast<double>(i) / n));
  return p;
}

// An arc of a circle from angle a0 to a1 (radians).
inline Polyline arc(cv::Point2d centre, double r, double a0, double a1, int n = 24) {
  Polyline p;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    p.push_back(centre + r * cv::Point2d(std::cos(a), std::sin(a)));
  }
  return p;
}

inline StrokeGraph graph_of(const std::vector<Polyline>& lines, const std::function<cv::Point2d(cv::Point2d)>& f = {},
                            int size = 400) {
  StrokeGraph g;
  g.width = g.height = size;
  const auto node_at = [&](cv::Point2d p) {
    for (const auto& n : g.nodes)
      if (cv::norm(n.position - p) < 1e-6) return n.id;
    g.nodes.push_back({static_cast<int>(g.nodes.size()), p, {}});
    return g.nodes.back().id;
  };
  for (const Polyline& raw : lines) {
    Polyline l = raw;
    if (f) for (auto& p : l) p = f(p);
    Stroke s;
    s.id = static_cast<int>(g.strokes.size());
    for (const auto& p : l) s.points.push_back({p, 2.0});
    s.from = node_at(l.front());
    s.to = cv::norm(l.front() - l.back()) < 1e-9 ? s.from : node_at(l.back());
    if (s.to == s.from) s.points.back().position = s.points.front().position;
    g.strokes.push_back(std::move(s));
  }
  g.order_strokes_ccw();
  g.validate();
  return g;
}

// The drawing's chains (stroke_chains) as the matcher sees them.
inline ChainGraph chain_graph(const StrokeGraph& g) { return ChainGraph(group_stroke_chains(g), {g.width, g.height}); }

}  // namespace celkit::kort::drawings
