#include <celkit/pipeline/evaluate_vectorization.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/contour/polygon_raster.h>
#include <celkit/core/chamfer.h>
#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/core/nearest_points.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/pipeline/evaluate_tween.h>
#include <celkit/vectorize/consolidation.h>
#include <celkit/vectorize/faint_marks.h>
#include <celkit/vectorize/ink_mask.h>
#include <celkit/vectorize/line_appearance.h>
#include <celkit/vectorize/potrace_outlines.h>
#include <celkit/vectorize/vectorizer.h>

namespace celkit::pipeline {
namespace {

constexpr double kSample = 0.5;     // px between curve samples
constexpr double kNearTruth = 4.0;  // px: line purity counts the samples this near the truth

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
  const VectorTruth truth = read_vector_truth(svg, image.size(), visible, vectorize::typical_line_width(ink));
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
  // Where celkit's point scores come from: the true points it has none for within the radius, and
  // its own that match none (the overlay's orange rings and red marks).
  const auto unmatched = [](const std::vector<cv::Point2d>& points, const std::vector<bool>& matched) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!matched[i]) out.push_back({points[i].x, points[i].y});
    return out;
  };
  const GraphPoints ours = graph_points(c.graph);
  const PointMatch junctions = match_points(ours.junctions, c.expected.junctions, c.options.radius);
  const PointMatch ends = match_points(ours.ends, c.expected.ends, c.options.radius);
  doc["points"] = {{"missed_junctions", unmatched(c.expected.junctions, junctions.truth)},
                   {"wrong_junctions", unmatched(ours.junctions, junctions.predicted)},
                   {"missed_ends", unmatched(c.expected.ends, ends.truth)},
                   {"wrong_ends", unmatched(ours.ends, ends.predicted)}};
  if (c.report) {
    doc["vectorized"] = {{"line_width_px", c.report->line_width},
                         {"lines_per_100_widths", c.report->lines_per_100_widths},
                         {"consolidated", c.report->consolidated},
                         {"faint_marks", c.report->faint_marks}};
  }
  return doc;
}

}  // namespace celkit::pipeline
