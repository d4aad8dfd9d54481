#include <celkit/vectorize/cross_section.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <celkit/core/median.h>

namespace celkit::vectorize {
namespace {

// Whether p is inside the ink's boundary: the half-level contour of the mask interpolated
// bilinearly between pixel centres. Along the axes it is the pixels' own edge; across a
// diagonal it runs through the staircase's steps, not round its corners, which a nearest-pixel
// test follows (and so measured diagonal lines up to a pixel too wide).
bool is_ink(const cv::Mat& ink, cv::Point2d p) {
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  const double fx = p.x - x, fy = p.y - y;
  const auto at = [&](int u, int v) {
    return u >= 0 && v >= 0 && u < ink.cols && v < ink.rows && ink.at<std::uint8_t>(v, u) != 0 ? 1.0 : 0.0;
  };
  const double level = (1 - fy) * ((1 - fx) * at(x, y) + fx * at(x + 1, y)) + fy * ((1 - fx) * at(x, y + 1) + fx * at(x + 1, y + 1));
  return level >= 0.5;
}

// The last sample from `p` along `direction`, in steps, that is still ink, up to `reach`;
// negative if the ink goes on past `reach`.
double ink_extent(const cv::Mat& ink, cv::Point2d p, cv::Point2d direction, double step, double reach) {
  double s = 0;
  while (is_ink(ink, p + (s + step) * direction)) {
    s += step;
    if (s > reach) return -1;
  }
  return s;
}

// Widths where no cross-section could be measured, from the measured ones beside them: linear
// between two, the nearest one past the last.
void interpolate_widths(std::vector<StrokeVertex>& v, const std::vector<bool>& measured) {
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (measured[i]) at.push_back(i);
  if (at.empty()) return;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (measured[i]) continue;
    const auto next = std::lower_bound(at.begin(), at.end(), i);
    if (next == at.begin()) {
      v[i].thickness = v[*next].thickness;
    } else if (next == at.end()) {
      v[i].thickness = v[at.back()].thickness;
    } else {
      const std::size_t a = *(next - 1), b = *next;
      const double s = static_cast<double>(i - a) / static_cast<double>(b - a);
      v[i].thickness = (1 - s) * v[a].thickness + s * v[b].thickness;
    }
  }
}

// The number of stroke ends at every node (a loop counts twice).
std::map<int, int> node_degrees(const StrokeGraph& g) {
  std::map<int, int> degree;
  for (const Stroke& s : g.strokes) ++degree[s.from], ++degree[s.to];
  return degree;
}

}  // namespace

void centre_on_ink(std::vector<StrokeVertex>& v, const cv::Mat& ink, const CrossSectionOptions& o) {
  if (v.size() < 3) return;
  std::vector<StrokeVertex> out = v;
  std::vector<bool> measured(v.size(), false);
  const std::size_t n = v.size();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const cv::Point2d p = v[i].position;
    if (!is_ink(ink, p)) continue;
    cv::Point2d t = v[std::min(i + 2, n - 1)].position - v[i >= 2 ? i - 2 : 0].position;
    const double length = cv::norm(t);
    if (length <= 0) continue;
    t *= 1.0 / length;
    const cv::Point2d normal(-t.y, t.x);
    const double longest = o.longest_over_width * std::max(1.0, v[i].thickness);
    const double plus = ink_extent(ink, p, normal, o.step_px, longest), minus = ink_extent(ink, p, -normal, o.step_px, longest);
    if (plus < 0 || minus < 0) continue;
    const double across = plus + minus + o.step_px;
    if (across > longest) continue;
    out[i].position = p + 0.5 * (plus - minus) * normal;
    out[i].thickness = across;
    measured[i] = true;
  }
  interpolate_widths(out, measured);
  v = std::move(out);
}

void extend_free_ends(StrokeGraph& g, const cv::Mat& ink, const CrossSectionOptions& o) {
  std::map<int, int> degree = node_degrees(g);
  for (Stroke& s : g.strokes) {
    for (const bool at_start : {true, false}) {
      const int node = at_start ? s.from : s.to;
      if (degree[node] != 1 || s.points.size() < 2) continue;
      const std::size_t n = s.points.size();
      const auto at = [&](std::size_t k) -> StrokeVertex& { return s.points[at_start ? k : n - 1 - k]; };
      const cv::Point2d end = at(0).position;
      // The direction over about two widths back from the end.
      const double reach = std::max(2.0, 2 * at(0).thickness);
      std::size_t k = 1;
      while (k + 1 < n && cv::norm(at(k).position - end) < reach) ++k;
      cv::Point2d out = end - at(k).position;
      const double length = cv::norm(out);
      if (length <= 0) continue;
      out *= 1.0 / length;
      if (!is_ink(ink, end)) continue;
      const double run = ink_extent(ink, end, out, o.step_px, 4 * std::max(1.0, at(0).thickness) + 2);
      if (run < 1.0) continue;  // already at the tip (or the ink goes on: not a free end of ink)
      const StrokeVertex tip{end + (run - 0.5) * out, 1.0};
      if (at_start)
        s.points.insert(s.points.begin(), tip);
      else
        s.points.push_back(tip);
      for (StrokeNode& nd : g.nodes)
        if (nd.id == node) nd.position = tip.position;
    }
  }
}

void narrow_junction_ends(StrokeGraph& g) {
  std::map<int, int> degree = node_degrees(g);
  for (Stroke& s : g.strokes) {
    const std::size_t n = s.points.size();
    if (n < 3) continue;
    const double zone = 0.5 * upper_median(stroke_thickness(s));
    for (const bool at_start : {true, false}) {
      if (degree[at_start ? s.from : s.to] < 3) continue;
      const auto at = [&](std::size_t k) -> StrokeVertex& { return s.points[at_start ? k : n - 1 - k]; };
      std::size_t beyond = 1;
      while (beyond + 1 < n && cv::norm(at(beyond).position - at(0).position) < zone) ++beyond;
      for (std::size_t k = 0; k < beyond; ++k) at(k).thickness = std::min(at(k).thickness, at(beyond).thickness);
    }
  }
}

}  // namespace celkit::vectorize
