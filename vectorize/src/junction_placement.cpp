#include <celkit/vectorize/junction_placement.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include <opencv2/imgproc.hpp>

#include <celkit/core/median.h>
#include <celkit/core/polyline.h>

namespace celkit::vectorize {
namespace {

constexpr double kSample = 0.5;  // px between the samples a line is fitted to

// One stroke's end at the node: the stroke, which end, and its vertices outwards from the node.
struct Branch {
  Stroke* stroke = nullptr;
  bool at_start = true;
  std::vector<cv::Point2d> points;  // outwards from the node
  std::vector<double> along;        // arc length from the node
};

Branch read_branch(Stroke& s, bool at_start) {
  Branch b{&s, at_start, {}, {}};
  const std::size_t n = s.points.size();
  for (std::size_t k = 0; k < n; ++k) {
    const cv::Point2d p = s.points[at_start ? k : n - 1 - k].position;
    b.along.push_back(k == 0 ? 0.0 : b.along.back() + cv::norm(p - b.points.back()));
    b.points.push_back(p);
  }
  return b;
}

// The branch every kSample px over [from, to] of its length.
void sample(const Branch& b, double from, double to, std::vector<cv::Point2f>& out) {
  std::size_t k = 1;
  for (double d = from; d <= to; d += kSample) {
    while (k + 1 < b.points.size() && b.along[k] < d) ++k;
    const double span = b.along[k] - b.along[k - 1];
    const double f = span > 0 ? std::clamp((d - b.along[k - 1]) / span, 0.0, 1.0) : 0.0;
    out.emplace_back(b.points[k - 1] + f * (b.points[k] - b.points[k - 1]));
  }
}

struct Line {
  cv::Point2d point, direction;  // direction of unit length
};

// The least-squares line through `samples`, if none of them lies farther than `tolerance` off it.
std::optional<Line> straight_line(const std::vector<cv::Point2f>& samples, double tolerance) {
  if (samples.size() < 4) return std::nullopt;
  cv::Vec4f fitted;
  cv::fitLine(samples, fitted, cv::DIST_L2, 0, 0.01, 0.01);
  const Line line{{fitted[2], fitted[3]}, {fitted[0], fitted[1]}};
  for (const auto& p : samples)
    if (std::abs((cv::Point2d(p) - line.point).cross(line.direction)) > tolerance) return std::nullopt;
  return line;
}

// The branch's stroke with its node end replaced by `to`: the vertices from the node up to the
// first that `keep` accepts go. Those kept within the merged `zone` of the old node were measured
// on the merged ink: they take the width of the first vertex beyond it, where narrower (as
// narrow_junction_ends does at the node). False, and the stroke untouched, if none would be left.
template <typename Keep>
bool reattach(const Branch& b, cv::Point2d to, double zone, Keep keep) {
  std::size_t first = 1;
  while (first < b.points.size() && !keep(b.points[first], b.along[first])) ++first;
  if (first >= b.points.size()) return false;
  std::vector<StrokeVertex> out(b.stroke->points);  // outwards from the node
  if (!b.at_start) std::reverse(out.begin(), out.end());
  std::size_t beyond = first;
  while (beyond + 1 < out.size() && b.along[beyond] < zone) ++beyond;
  for (std::size_t k = first; k < beyond; ++k) out[k].thickness = std::min(out[k].thickness, out[beyond].thickness);
  out.erase(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(first));
  out.insert(out.begin(), {to, out.front().thickness});
  if (!b.at_start) std::reverse(out.begin(), out.end());
  b.stroke->points = std::move(out);
  return true;
}

// For each node, the two strokes chained through it.
std::map<int, std::pair<int, int>> lines_through_nodes(const StrokeGraph& g) {
  std::map<int, std::pair<int, int>> through;
  for (const auto& chain : g.chains)
    for (std::size_t k = 1; k < chain.strokes.size(); ++k) {
      const Stroke& a = g.stroke(chain.strokes[k - 1]);
      const Stroke& b = g.stroke(chain.strokes[k]);
      const int shared = a.to == b.from || a.to == b.to ? a.to : a.from;
      through[shared] = {a.id, b.id};
    }
  return through;
}

// A T of the chained graph: the two strokes of the line through the node (the bar) and the
// third (the stem), each read outwards.
struct Tee {
  Branch bar[2], stem;
};

std::optional<Tee> read_tee(const StrokeNode& node, const std::map<int, Stroke*>& by_id,
                            const std::map<int, std::pair<int, int>>& through) {
  const auto line = through.find(node.id);
  if (node.strokes.size() != 3 || line == through.end()) return std::nullopt;
  std::vector<Branch> bar, stem;
  for (int id : node.strokes) {
    Stroke& s = *by_id.at(id);
    if (s.from == s.to) return std::nullopt;  // a loop: its two ends are both here
    (id == line->second.first || id == line->second.second ? bar : stem).push_back(read_branch(s, s.from == node.id));
  }
  if (bar.size() != 2 || stem.size() != 1) return std::nullopt;
  return Tee{{bar[0], bar[1]}, stem[0]};
}

// The nearest point of `path` to `p`.
cv::Point2d nearest_on(const std::vector<cv::Point2d>& path, cv::Point2d p) {
  const double at = nearest_position(path, p);
  const auto k = std::min(static_cast<std::size_t>(at), path.size() - 1);
  return k + 1 < path.size() ? path[k] + (at - static_cast<double>(k)) * (path[k + 1] - path[k]) : path[k];
}

// Where the tee's lines meet on paper, from its node at `at` and its line width `w`: on the bar's
// centreline beyond the merged zone (straight across it), (w / 2) cot(alpha) from the node's foot
// on it, away from the stem's acute side. None where the tee is not one: a branch too short to
// read beyond the zone, a stem that bends, a bar that turns at the node, a stem too close to the bar.
std::optional<cv::Point2d> drawn_meeting(const Tee& t, cv::Point2d at, double w, const JunctionPlacement& o) {
  const double zone = o.zone_widths * w, reach = zone + o.fit_widths * w;
  for (const Branch* b : {&t.bar[0], &t.bar[1], &t.stem})
    if (b->along.back() < zone + w) return std::nullopt;
  std::vector<cv::Point2f> stem_samples;
  sample(t.stem, zone, std::min(reach, t.stem.along.back()), stem_samples);
  const auto stem_line = straight_line(stem_samples, o.max_residual_widths * w);
  if (!stem_line) return std::nullopt;
  std::vector<cv::Point2d> bar_path;
  for (const int side : {0, 1}) {
    std::vector<cv::Point2f> out;
    sample(t.bar[side], zone, std::min(reach, t.bar[side].along.back()), out);
    if (side == 0) std::reverse(out.begin(), out.end());
    bar_path.insert(bar_path.end(), out.begin(), out.end());
  }
  const cv::Point2d u0 = bar_path.front() - at, u1 = bar_path.back() - at;
  if (std::min(cv::norm(u0), cv::norm(u1)) < zone || angle_between(u0, u1) < CV_PI - o.max_bar_turn_degrees * CV_PI / 180)
    return std::nullopt;  // a bar that curls back to the node, or turns at it (a Y)
  const cv::Point2d stem_out = (cv::Point2d(stem_samples.back()) - at).dot(stem_line->direction) >= 0 ? stem_line->direction
                                                                                                      : -stem_line->direction;
  const double alpha0 = angle_between(stem_out, u0), alpha1 = angle_between(stem_out, u1);
  const double alpha = std::min(alpha0, alpha1);
  if (alpha < o.min_angle_degrees * CV_PI / 180) return std::nullopt;
  const cv::Point2d obtuse = alpha0 < alpha1 ? u1 : u0;
  return nearest_on(bar_path, at) + 0.5 * w / std::tan(alpha) * (obtuse * (1.0 / cv::norm(obtuse)));
}

}  // namespace

void place_t_junctions(StrokeGraph& g, const JunctionPlacement& o) {
  std::map<int, Stroke*> by_id;
  for (Stroke& s : g.strokes) by_id[s.id] = &s;
  const auto through = lines_through_nodes(g);
  for (StrokeNode& node : g.nodes) {
    const auto tee = read_tee(node, by_id, through);
    if (!tee) continue;
    std::vector<double> widths;
    for (const Branch* b : {&tee->bar[0], &tee->bar[1], &tee->stem})
      for (const auto& v : b->stroke->points) widths.push_back(v.thickness);
    const double w = std::max(1.0, upper_median(std::move(widths)));
    const auto meet = drawn_meeting(*tee, node.position, w, o);
    if (!meet || cv::norm(*meet - node.position) > o.max_slide_widths * w) continue;
    // The bar's strokes keep their vertices beyond the meeting point, the stem all but its end.
    const std::vector<Stroke> before{*tee->bar[0].stroke, *tee->bar[1].stroke, *tee->stem.stroke};
    const double zone = o.zone_widths * w;
    bool moved = true;
    for (const Branch& b : tee->bar) {
      // Out along this stroke: towards its first vertex beyond the zone.
      std::size_t k = 1;
      while (k + 1 < b.points.size() && b.along[k] < zone) ++k;
      const cv::Point2d out = b.points[k] - *meet;
      moved = moved && reattach(b, *meet, zone, [&](cv::Point2d p, double) { return (p - *meet).dot(out) > 0; });
    }
    moved = moved && reattach(tee->stem, *meet, zone, [](cv::Point2d, double) { return true; });
    if (!moved) {
      *tee->bar[0].stroke = before[0], *tee->bar[1].stroke = before[1], *tee->stem.stroke = before[2];
      continue;
    }
    node.position = *meet;
  }
  g.order_strokes_ccw();
}

}  // namespace celkit::vectorize
