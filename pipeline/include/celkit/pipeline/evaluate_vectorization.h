#pragma once
// Scoring a stroke graph against vector ground truth (issue 5's evaluation): centreline Chamfer
// distance both ways, precision and recall of junctions and of free ends within a radius, and
// the stroke count against the truth's.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <celkit/core/stroke_graph.h>
#include <celkit/pipeline/vector_truth.h>
#include <celkit/vectorize/vectorizer.h>

namespace celkit::pipeline {

// Predicted points matched one to one to true points within a radius, nearest pairs first.
struct PointMatch {
  std::vector<bool> predicted, truth;  // which points found a partner
  std::size_t matched = 0;
  // Precision and recall; an empty side scores 1 for the other's emptiness and 0 otherwise.
  std::pair<double, double> precision_recall() const {
    if (predicted.empty() || truth.empty()) return {predicted.empty() ? 1.0 : 0.0, truth.empty() ? 1.0 : 0.0};
    return {static_cast<double>(matched) / predicted.size(), static_cast<double>(matched) / truth.size()};
  }
};
PointMatch match_points(const std::vector<cv::Point2d>& predicted, const std::vector<cv::Point2d>& truth, double radius);

// A graph's points as the scores count them: its junctions (nodes of 3 strokes or more) and its
// free ends (nodes of one), in node order.
struct GraphPoints {
  std::vector<cv::Point2d> junctions, ends;
};
GraphPoints graph_points(const StrokeGraph& graph);

struct VectorScores {
  double chamfer_to_truth = 0, chamfer_from_truth = 0;  // px: mean distance of each curve's points to the other
  double junction_precision = 0, junction_recall = 0;
  double end_precision = 0, end_recall = 0;
  std::size_t strokes = 0, truth_strokes = 0;
  std::size_t lines = 0;  // the graph's chains (the lines drawn), or its strokes if it has none
  // How well the lines follow the truth's strokes: over the line's length within 4 px of the
  // truth, the share that lies nearest to the one true stroke it follows most (1: no line runs
  // on from one true stroke into another). A count of lines alone rewards chaining across
  // junctions; this shows what such chaining costs. 0 if nothing lies near the truth.
  double line_purity = 0;
  double stroke_ratio() const { return truth_strokes ? static_cast<double>(strokes) / truth_strokes : 0; }
  double line_ratio() const { return truth_strokes ? static_cast<double>(lines) / truth_strokes : 0; }
  double junction_f1() const {
    const double sum = junction_precision + junction_recall;
    return sum > 0 ? 2 * junction_precision * junction_recall / sum : 0;
  }
};

// Junctions are nodes with 3 or more strokes, ends nodes with one; a prediction matches a truth
// point within `radius` px, one to one, nearest first.
VectorScores score_vectorization(const StrokeGraph& graph, const VectorTruth& truth, double radius = 3.0);

// What outline tracers (potrace) and stroke graphs both give: the ink they cover, drawn again.
// `coverage` is the redraw's coverage (CV_8U, 0-255: antialiased for strokes, 0/255 for filled
// outlines), `art` the redraw as line art (dark on white: render_line_art for a graph, in its
// fitted appearance), `ink` the scan's ink mask, `scan` the scan itself and `marks` its marks on
// white (vectorize::marks_on_white). IoU of the coverage above half against the ink, the Chamfer
// distance (px, both ways averaged) between the two masks' boundaries, and the art's AnimeInbet
// Chamfer distance (x1e5, evaluate_tween.h) against the scan and against its marks: how far the
// drawing drawn again is from the drawing. Against the scan itself, a grey paper is ink
// everywhere and JPEG noise is ink around every line; against the marks, neither is.
struct InkScores {
  double iou = 0, outline_chamfer = 0, redraw_chamfer = 0, redraw_marks_chamfer = 0;
};
InkScores score_ink(const cv::Mat& coverage, const cv::Mat& art, const cv::Mat& ink, const cv::Mat& scan,
                    const cv::Mat& marks);

// `celkit eval vectorize`: celkit's stroke graph (vectorized now, or the one given) and the plain
// thinning skeleton scored against the same truth in one run, and the ink each covers beside
// potrace's outlines filled.
struct VectorizationEvalOptions {
  std::filesystem::path graph;  // celkit's graph to score; empty: vectorize the scan now
  double radius = 3.0;          // px within which junctions and ends match
  bool visible_only = false;    // keep only the truth near the scan's ink and faint marks (read_vector_truth)
  vectorize::ConsolidateOptions consolidate;  // when vectorizing now
};

struct VectorizationComparison {
  std::filesystem::path scan, truth;
  VectorizationEvalOptions options;
  std::size_t truth_strokes = 0, truth_junctions = 0, truth_ends = 0;
  struct Method {
    std::string method;
    VectorScores scores;
  };
  struct Ink {
    std::string method;
    InkScores scores;
  };
  VectorTruth expected;          // the truth as scored
  StrokeGraph graph;             // celkit's graph as scored
  std::vector<Method> methods;  // celkit, plain skeleton
  // celkit, plain skeleton, potrace, and the scan's own ink mask: the floor of the redraw
  // distance for any vectorization that draws only the ink (JPEG noise and a grey paper are
  // "ink" to AnimeInbet's threshold, not to the mask).
  std::vector<Ink> ink;
  std::optional<vectorize::VectorizeReport> report;  // when celkit vectorized the scan now
};
VectorizationComparison compare_vectorization(const std::filesystem::path& scan, const std::filesystem::path& truth,
                                              const VectorizationEvalOptions& options = {});

// What a person checks the scores by: the scan faded, the truth's lines thick in grey under
// celkit's strokes, and the points matched within the radius: true junctions and ends found
// (green rings) or missed (orange), celkit's junctions (red crosses) and ends (red rings) that
// match nothing.
cv::Mat vectorization_overlay(const cv::Mat& scan, const VectorizationComparison& comparison);

// {"scan", "truth", "radius_px", "visible_only", "truth_junctions", "truth_ends",
//  "methods": [{"method", "scores": {...}}],
//  "ink": [{"method", "iou", "outline_chamfer_px", "redraw_chamfer_x1e5", "redraw_marks_chamfer_x1e5"}],
//  "vectorized": {"line_width_px", "lines_per_100_widths", "consolidated"}   (when vectorized now)}
nlohmann::json to_json(const VectorScores& scores);
nlohmann::json to_json(const VectorizationComparison& comparison);

}  // namespace celkit::pipeline
