#include <celkit/pipeline/evaluate_vectorization.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/contour/polygon_raster.h>
#include <celkit/core/chamfer.h>
#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/core/nearest_points.h>
#include <celkit/core/segment_crossing.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/core/svg_polylines.h>
#include <celkit/pipeline/evaluate_tween.h>
#include <celkit/vectorize/faint_marks.h>
#include <celkit/vectorize/ink_mask.h>
#include <celkit/vectorize/line_appearance.h>
#include <celkit/vectorize/potrace_outlines.h>
#include <celkit/vectorize/vectorizer.h>

namespace celkit::pipeline {
namespace {

constexpr double kVisibleReach = 2.0;  // px from ink that counts as visible
constexpr double kTouch = 2.0;         // px: an end this close to another line makes a T
constexpr double kBranchReach = 6.0;   // px from a junction at which a branch's direction is read
// Branches less than this angle apart are one: at kBranchReach they are under 3 px apart, inside
// one line's width of ink, so no drawing shows them as two.
const double kSameBranch = std::cos(0.5);
constexpr double kSample = 0.5;        // px between curve samples
constexpr double kNearTruth = 4.0;     // px: line purity counts the samples this near the truth

std::optional<cv::Point2d> cross(cv::Point2d p, cv::Point2d p2, cv::Point2d q, cv::Point2d q2) {
  if (const auto c = segment_crossing(p, p2, q, q2)) return p + c->along_first * (p2 - p);
  return std::nullopt;
}

// Points closer than `radius` become one (their mean).
std::vector<cv::Point2d> merge_close(const std::vector<cv::Point2d>& points, double radius) {
  std::vector<cv::Point2d> out;
  std::vector<int> count;
  for (const auto& p : points) {
    bool merged = false;
    for (std::size_t k = 0; k < out.size() && !merged; ++k) {
      if (cv::norm(out[k] - p) < radius) {
        out[k] = (out[k] * count[k] + p) * (1.0 / (count[k] + 1)), ++count[k], merged = true;
      }
    }
    if (!merged) out.push_back(p), count.push_back(1);
  }
  return out;
}

// The drawing's polylines scaled onto the raster and sampled every kSample px. With `near_ink`,
// each is cut into its runs near the ink; a polyline seen whole keeps its closedness.
void add_visible_runs(const SvgPolylines& drawing, cv::Size size, const cv::Mat& near_ink, VectorTruth& truth,
                      std::vector<bool>& closed) {
  for (std::size_t k = 0; k < drawing.polylines.size(); ++k) {
    std::vector<cv::Point2d> scaled;
    for (const auto& p : drawing.polylines[k]) scaled.push_back(svg_to_pixel(drawing, p, size));
    const auto samples = sample_polyline(scaled, kSample);
    if (near_ink.empty()) {
      truth.polylines.push_back(samples);
      closed.push_back(drawing.closed[k]);
      continue;
    }
    std::vector<cv::Point2d> run;
    const auto flush = [&] {
      if (run.size() >= 2) truth.polylines.push_back(run), closed.push_back(false);
      run.clear();
    };
    for (const auto& p : samples) {
      const cv::Point q(cvRound(p.x), cvRound(p.y));
      const bool seen = q.x >= 0 && q.y >= 0 && q.x < size.width && q.y < size.height && near_ink.at<uchar>(q);
      if (seen) run.push_back(p);
      else flush();
    }
    if (run.size() == samples.size()) {
      truth.polylines.push_back(run), closed.push_back(drawing.closed[k]);
      run.clear();
    }
    flush();
  }
}

// The ends of the open polylines: free ends into truth.ends, ends that touch another polyline
// (a T) into `junctions`.
void add_ends(const std::vector<bool>& closed, VectorTruth& truth, std::vector<cv::Point2d>& junctions) {
  const auto& lines = truth.polylines;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (closed[k]) continue;
    for (const auto& end : {lines[k].front(), lines[k].back()}) {
      bool touches = false;
      for (std::size_t m = 0; m < lines.size() && !touches; ++m) {
        if (m == k) continue;
        touches = std::any_of(lines[m].begin(), lines[m].end(), [&](cv::Point2d p) { return cv::norm(p - end) <= kTouch; });
      }
      (touches ? junctions : truth.ends).push_back(end);
    }
  }
}

// Crossings between polylines (X junctions), among segments binned in a coarse grid.
void add_crossings(const std::vector<std::vector<cv::Point2d>>& lines, std::vector<cv::Point2d>& junctions) {
  const double cell = 8;
  std::map<std::pair<int, int>, std::vector<std::pair<std::size_t, std::size_t>>> grid;
  for (std::size_t k = 0; k < lines.size(); ++k)
    for (std::size_t i = 1; i < lines[k].size(); ++i) {
      const cv::Point2d m = 0.5 * (lines[k][i] + lines[k][i - 1]);
      grid[{static_cast<int>(m.x / cell), static_cast<int>(m.y / cell)}].emplace_back(k, i);
    }
  for (const auto& [key, segments] : grid) {
    for (int dx = 0; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        if (dx == 0 && dy < 0) continue;
        const auto it = grid.find({key.first + dx, key.second + dy});
        if (it == grid.end()) continue;
        for (const auto& [ka, ia] : segments)
          for (const auto& [kb, ib] : it->second) {
            if (ka == kb || (dx == 0 && dy == 0 && ka > kb)) continue;
            const auto& a = lines[ka];
            const auto& b = lines[kb];
            if (const auto x = cross(a[ia - 1], a[ia], b[ib - 1], b[ib])) junctions.push_back(*x);
          }
      }
  }
}

// The directions in which lines leave `p`: each line passing within kTouch of it, followed both ways
// from its nearest sample to kBranchReach px away. Directions within kSameBranch are one branch. A
// junction has three branches or more: a line drawn twice over itself, or two lines joined end to
// end (two branches), is none, though the SVG's ends touch there.
int branch_count(cv::Point2d p, const std::vector<std::vector<cv::Point2d>>& lines, const std::vector<bool>& closed) {
  std::vector<cv::Point2d> directions;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const auto& line = lines[k];
    const auto n = static_cast<long>(line.size());
    if (n < 2) continue;
    long nearest = 0;
    for (long i = 1; i < n; ++i)
      if (cv::norm(line[i] - p) < cv::norm(line[nearest] - p)) nearest = i;
    if (cv::norm(line[nearest] - p) > kTouch) continue;
    for (const long step : {-1L, 1L}) {
      for (long i = nearest + step, walked = 0; walked < n; i += step, ++walked) {
        if (closed[k]) i = (i + n) % n;
        if (i < 0 || i >= n) break;
        if (const cv::Point2d d = line[i] - p; cv::norm(d) >= kBranchReach) {
          const cv::Point2d u = d * (1.0 / cv::norm(d));
          if (std::none_of(directions.begin(), directions.end(), [&](cv::Point2d v) { return u.dot(v) > kSameBranch; }))
            directions.push_back(u);
          break;
        }
      }
    }
  }
  return static_cast<int>(directions.size());
}

// VectorScores::line_purity: the lines as chains of strokes, or each stroke a line of its own.
double line_purity(const StrokeGraph& graph, const VectorTruth& truth) {
  std::vector<cv::Point2d> expected;
  std::vector<std::size_t> owner;
  for (std::size_t k = 0; k < truth.polylines.size(); ++k)
    for (const auto& p : truth.polylines[k]) expected.push_back(p), owner.push_back(k);
  if (expected.empty() || graph.strokes.empty()) return 0;
  std::vector<std::vector<int>> lines;
  for (const auto& c : graph.chains) lines.push_back(c.strokes);
  if (lines.empty())
    for (const auto& s : graph.strokes) lines.push_back({s.id});
  const NearestPoints nearest(expected);
  double pure = 0, near = 0;
  for (const auto& line : lines) {
    std::vector<cv::Point2d> samples;
    for (int id : line) {
      const auto more = sample_polyline(stroke_polyline(graph.stroke(id)), kSample);
      samples.insert(samples.end(), more.begin(), more.end());
    }
    std::map<std::size_t, double> votes;
    for (const auto& hit : nearest.nearest(samples))
      if (hit.distance <= kNearTruth) votes[owner[hit.index]] += 1;
    double most = 0;
    for (const auto& [stroke, count] : votes) most = std::max(most, count), near += count;
    pure += most;
  }
  return near > 0 ? pure / near : 0;
}

}  // namespace

PointMatch match_points(const std::vector<cv::Point2d>& predicted, const std::vector<cv::Point2d>& truth, double radius) {
  PointMatch m;
  m.predicted.assign(predicted.size(), false), m.truth.assign(truth.size(), false);
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < predicted.size(); ++i)
    for (std::size_t j = 0; j < truth.size(); ++j)
      if (const double d = cv::norm(predicted[i] - truth[j]); d <= radius) pairs.emplace_back(d, i, j);
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [d, i, j] : pairs)
    if (!m.predicted[i] && !m.truth[j]) m.predicted[i] = m.truth[j] = true, ++m.matched;
  return m;
}

GraphPoints graph_points(const StrokeGraph& graph) {
  GraphPoints p;
  for (const auto& n : graph.nodes) {
    if (n.is_junction()) p.junctions.push_back(n.position);
    if (n.is_end()) p.ends.push_back(n.position);
  }
  return p;
}

VectorTruth read_vector_truth(const std::filesystem::path& svg, cv::Size size, const cv::Mat& visible_ink) {
  const SvgPolylines drawing = read_svg_polylines(svg);
  cv::Mat near_ink;
  if (!visible_ink.empty()) {
    if (visible_ink.size() != size) throw InputError(svg.string() + ": the line art's size differs from the raster's");
    cv::Mat paper_distance;
    cv::distanceTransform(visible_ink == 0, paper_distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    near_ink = paper_distance <= kVisibleReach;
  }
  VectorTruth truth;
  truth.strokes = drawing.polylines.size();
  std::vector<bool> closed;
  add_visible_runs(drawing, size, near_ink, truth, closed);
  std::vector<cv::Point2d> junctions;
  add_ends(closed, truth, junctions);
  add_crossings(truth.polylines, junctions);
  truth.junctions.clear();
  for (const auto& j : merge_close(junctions, kTouch))
    if (branch_count(j, truth.polylines, closed) >= 3) truth.junctions.push_back(j);
  truth.ends = merge_close(truth.ends, kTouch);
  return truth;
}

InkScores score_ink(const cv::Mat& coverage, const cv::Mat& art, const cv::Mat& ink, const cv::Mat& scan,
                    const cv::Mat& marks) {
  InkScores s;
  const cv::Mat drawn = coverage > 127;
  s.iou = iou(drawn, ink != 0);
  s.redraw_chamfer = animeinbet_chamfer(art, scan);
  s.redraw_marks_chamfer = animeinbet_chamfer(art, marks);
  const auto boundary = [](const cv::Mat& m) {
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(m != 0, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
    std::vector<cv::Point2d> points;
    for (const auto& c : contours)
      for (const auto& p : c) points.emplace_back(p);
    return points;
  };
  const auto a = boundary(drawn), b = boundary(ink);
  if (!a.empty() && !b.empty()) s.outline_chamfer = chamfer_distance(a, b).mean();
  return s;
}

VectorScores score_vectorization(const StrokeGraph& graph, const VectorTruth& truth, double radius) {
  VectorScores s;
  std::vector<cv::Point2d> predicted, expected;
  for (const auto& stroke : graph.strokes) {
    const auto samples = sample_polyline(stroke_polyline(stroke), kSample);
    predicted.insert(predicted.end(), samples.begin(), samples.end());
  }
  for (const auto& line : truth.polylines) expected.insert(expected.end(), line.begin(), line.end());
  if (!predicted.empty() && !expected.empty()) {
    const ChamferDistance d = chamfer_distance(predicted, expected);
    s.chamfer_to_truth = d.a_to_b, s.chamfer_from_truth = d.b_to_a;
  }
  const GraphPoints points = graph_points(graph);
  std::tie(s.junction_precision, s.junction_recall) = match_points(points.junctions, truth.junctions, radius).precision_recall();
  std::tie(s.end_precision, s.end_recall) = match_points(points.ends, truth.ends, radius).precision_recall();
  s.strokes = graph.strokes.size();
  s.lines = graph.chains.empty() ? graph.strokes.size() : graph.chains.size();
  s.line_purity = line_purity(graph, truth);
  s.truth_strokes = truth.strokes;
  return s;
}

VectorizationComparison compare_vectorization(const std::filesystem::path& scan, const std::filesystem::path& svg,
                                              const VectorizationEvalOptions& options) {
  const cv::Mat image = read_image(scan);
  const cv::Mat ink = vectorize::ink_mask(image);
  // Drawn lightly is drawn: the faint marks are visible ink as well.
  const cv::Mat visible = options.visible_only ? ink | vectorize::faint_mark_mask(vectorize::ink_contrast(image), ink, {}) : cv::Mat();
  const VectorTruth truth = read_vector_truth(svg, image.size(), visible);
  VectorizationComparison c;
  StrokeGraph ours;
  if (options.graph.empty()) {
    vectorize::VectorizeOptions vectorizing;
    vectorizing.consolidate = options.consolidate;
    c.report.emplace();
    ours = vectorize::vectorize_image(image, ink, vectorizing, &*c.report);
  } else {
    ours = read_stroke_graph(options.graph);
  }
  StrokeGraph plain = vectorize::plain_skeleton(ink);
  plain.appearance = vectorize::fit_line_appearance(plain, image);
  c.scan = scan, c.truth = svg, c.options = options;
  c.expected = truth, c.graph = ours;
  c.truth_strokes = truth.strokes, c.truth_junctions = truth.junctions.size(), c.truth_ends = truth.ends.size();
  c.methods = {{"celkit", score_vectorization(ours, truth, options.radius)},
               {"plain skeleton", score_vectorization(plain, truth, options.radius)}};
  const cv::Mat potrace = contour::rasterize_polygons(vectorize::potrace_outlines(ink), ink.size()) != 0;
  const cv::Mat marks = vectorize::marks_on_white(image);
  const auto drawn = [&](const StrokeGraph& g) {
    return score_ink(render_strokes_antialiased(g, ink.size()), render_line_art(g), ink, image, marks);
  };
  c.ink = {{"celkit", drawn(ours)},
           {"plain skeleton", drawn(plain)},
           {"potrace", score_ink(potrace, 255 - potrace, ink, image, marks)},
           {"scan's ink mask", score_ink(ink, 255 - ink, ink, image, marks)}};
  return c;
}

nlohmann::json to_json(const VectorScores& s) {
  return {{"chamfer_to_truth_px", s.chamfer_to_truth}, {"chamfer_from_truth_px", s.chamfer_from_truth},
          {"junction_precision", s.junction_precision}, {"junction_recall", s.junction_recall},
          {"junction_f1", s.junction_f1()},
          {"end_precision", s.end_precision}, {"end_recall", s.end_recall},
          {"strokes", s.strokes}, {"truth_strokes", s.truth_strokes}, {"stroke_ratio", s.stroke_ratio()},
          {"lines", s.lines}, {"line_ratio", s.line_ratio()}, {"line_purity", s.line_purity}};
}

nlohmann::json to_json(const VectorizationComparison& c) {
  nlohmann::json doc = {{"scan", c.scan.string()}, {"truth", c.truth.string()}, {"radius_px", c.options.radius},
                        {"visible_only", c.options.visible_only}, {"truth_junctions", c.truth_junctions},
                        {"truth_ends", c.truth_ends}};
  for (const auto& [method, s] : c.methods) doc["methods"].push_back({{"method", method}, {"scores", to_json(s)}});
  for (const auto& [method, s] : c.ink)
    doc["ink"].push_back({{"method", method},
                          {"iou", s.iou},
                          {"outline_chamfer_px", s.outline_chamfer},
                          {"redraw_chamfer_x1e5", s.redraw_chamfer},
                          {"redraw_marks_chamfer_x1e5", s.redraw_marks_chamfer}});
  if (c.report) {
    doc["vectorized"] = {{"line_width_px", c.report->line_width},
                         {"lines_per_100_widths", c.report->lines_per_100_widths},
                         {"consolidated", c.report->consolidated},
                         {"faint_marks", c.report->faint_marks}};
  }
  return doc;
}

}  // namespace celkit::pipeline
