// celkit eval segment --masks DIR --truth DIR [--threshold X] [--json]
// celkit eval vectorize --scan S --truth T.svg [--graph G.json] [--visible-only] [--json]
// celkit eval inbetween KEY_A KEY_B --layers-a LA --layers-b LB --truth T [--t 0.5] [--json]
// celkit eval tween KEY_A KEY_B --truth T [--t 0.5] [--edits E] [--json]
#include <cstdio>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <nlohmann/json.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/stroke_graph.h>
#include <celkit/pipeline/evaluate_segmentation.h>
#include <celkit/pipeline/evaluate_vectorization.h>
#include <celkit/contour/layer_edits.h>
#include <celkit/core/error.h>
#include <celkit/core/rgba.h>
#include <celkit/pipeline/evaluate_inbetween.h>
#include <celkit/pipeline/raster_inbetween.h>
#include <celkit/pipeline/evaluate_tween.h>
#include <celkit/contour/polygon_raster.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/vectorize/ink_mask.h>
#include <celkit/vectorize/potrace_outlines.h>
#include <celkit/vectorize/vectorizer.h>

#include "commands.h"

namespace celkit::cli {
namespace {

struct SegmentEvalArguments {
  std::string masks, truth;
  double threshold = 0.95;
  bool json = false;
};

void run_segment_eval(const SegmentEvalArguments& a) {
  const pipeline::SegmentationScores s = pipeline::evaluate_segmentation(a.masks, a.truth, a.threshold);
  if (a.json) {
    std::printf("%s\n", pipeline::to_json(s).dump().c_str());
    return;
  }
  for (const pipeline::MaskScore& f : s.frames) std::printf("%-32s IoU %.4f\n", f.frame.c_str(), f.iou);
  std::printf("frames %zu  mean IoU %.4f  min IoU %.4f (%s)\n", s.frames.size(), s.mean_iou, s.min_iou,
              s.min_frame.c_str());
  std::printf("below %.3f: %zu frame(s)", s.threshold, s.below.size());
  for (const std::string& f : s.below) std::printf(" %s", f.c_str());
  std::printf("\n");
  if (!s.unmatched.empty()) std::printf("masks without a true mask: %zu\n", s.unmatched.size());
}

struct VectorizeEvalArguments {
  std::string scan, truth, graph;
  double radius = 3.0;
  bool visible_only = false, json = false;
};

nlohmann::json scores_json(const pipeline::VectorScores& s) {
  return {{"chamfer_to_truth_px", s.chamfer_to_truth}, {"chamfer_from_truth_px", s.chamfer_from_truth},
          {"junction_precision", s.junction_precision}, {"junction_recall", s.junction_recall},
          {"end_precision", s.end_precision}, {"end_recall", s.end_recall},
          {"strokes", s.strokes}, {"truth_strokes", s.truth_strokes}, {"stroke_ratio", s.stroke_ratio()}};
}

// celkit's graph (vectorized now, or the one given) and the plain thinning skeleton, scored in
// the same run against the same truth.
void run_vectorize_eval(const VectorizeEvalArguments& a) {
  const cv::Mat image = read_image(a.scan);
  const cv::Mat ink = vectorize::ink_mask(image);
  const pipeline::VectorTruth truth =
      pipeline::read_vector_truth(a.truth, image.size(), a.visible_only ? ink : cv::Mat());
  const StrokeGraph ours = a.graph.empty() ? vectorize::vectorize_ink(ink) : read_stroke_graph(a.graph);
  const StrokeGraph plain = vectorize::plain_skeleton(ink);
  const std::pair<const char*, pipeline::VectorScores> rows[] = {
      {"celkit", pipeline::score_vectorization(ours, truth, a.radius)},
      {"plain skeleton", pipeline::score_vectorization(plain, truth, a.radius)}};
  // Ink coverage, where potrace's outlines compare with the strokes drawn at their widths.
  const std::pair<const char*, pipeline::InkScores> ink_rows[] = {
      {"celkit", pipeline::score_ink(render_strokes(ours, ink.size()), ink)},
      {"plain skeleton", pipeline::score_ink(render_strokes(plain, ink.size()), ink)},
      {"potrace", pipeline::score_ink(contour::rasterize_polygons(vectorize::potrace_outlines(ink), ink.size()), ink)}};
  if (a.json) {
    nlohmann::json doc = {{"scan", a.scan}, {"truth", a.truth}, {"radius_px", a.radius}, {"visible_only", a.visible_only},
                          {"truth_junctions", truth.junctions.size()}, {"truth_ends", truth.ends.size()}};
    for (const auto& [method, s] : rows) doc["methods"].push_back({{"method", method}, {"scores", scores_json(s)}});
    for (const auto& [method, s] : ink_rows)
      doc["ink"].push_back({{"method", method}, {"iou", s.iou}, {"outline_chamfer_px", s.outline_chamfer}});
    std::printf("%s\n", doc.dump().c_str());
    return;
  }
  std::printf("%s against %s: %zu true strokes, %zu junctions, %zu ends; matches within %.1f px\n", a.scan.c_str(),
              a.truth.c_str(), truth.strokes, truth.junctions.size(), truth.ends.size(), a.radius);
  std::printf("%-15s %9s %9s %7s %7s %7s %7s %8s %6s\n", "method", "CD->true", "CD<-true", "junc P", "junc R", "end P",
              "end R", "strokes", "ratio");
  for (const auto& [method, s] : rows) {
    std::printf("%-15s %9.3f %9.3f %7.3f %7.3f %7.3f %7.3f %8zu %6.2f\n", method, s.chamfer_to_truth,
                s.chamfer_from_truth, s.junction_precision, s.junction_recall, s.end_precision, s.end_recall, s.strokes,
                s.stroke_ratio());
  }
  std::printf("ink coverage against the scan's ink (strokes drawn at their widths; potrace's outlines filled):\n");
  std::printf("%-15s %9s %12s\n", "method", "IoU", "outline CD");
  for (const auto& [method, s] : ink_rows) std::printf("%-15s %9.4f %12.3f\n", method, s.iou, s.outline_chamfer);
}

struct InbetweenEvalArguments {
  std::string key_a, key_b, layers_a, layers_b, names, edits, truth;
  double t = 0.5;
  bool json = false;
};

// celkit's raster inbetween and the baselines a user already has, scored against the true frame.
void run_inbetween_eval(const InbetweenEvalArguments& a) {
  const cv::Mat key_a = read_image(a.key_a), key_b = read_image(a.key_b), truth_image = read_image(a.truth);
  if (truth_image.size() != key_a.size()) {
    throw InputError(a.truth + ": " + std::to_string(truth_image.cols) + "x" + std::to_string(truth_image.rows) +
                     ", but the keys are " + std::to_string(key_a.cols) + "x" + std::to_string(key_a.rows));
  }
  const auto edits = a.edits.empty() ? std::map<int, contour::LayerEdits>{} : contour::read_layer_edits(a.edits);
  const pipeline::RasterInbetween celkit(key_a, key_b, contour::read_layer_partition(a.layers_a, a.names),
                                         contour::read_layer_partition(a.layers_b, a.names), {}, edits);
  const cv::Mat truth = premultiply(straight_rgba(truth_image));
  std::vector<pipeline::MethodScores> rows{
      {"celkit", pipeline::score_inbetween(premultiply(straight_rgba(celkit.at(a.t).rgba)), truth)}};
  for (auto& baseline : pipeline::score_baselines(key_a, key_b, truth, a.t)) rows.push_back(std::move(baseline));
  if (a.json) {
    nlohmann::json doc = {{"key_a", a.key_a}, {"key_b", a.key_b}, {"truth", a.truth}, {"t", a.t}};
    for (const auto& [method, s] : rows) {
      doc["methods"].push_back({{"method", method}, {"iou", s.iou}, {"psnr_db", s.psnr}, {"ssim", s.ssim},
                                {"edge_chamfer_px", s.edge_chamfer}});
    }
    std::printf("%s\n", doc.dump().c_str());
    return;
  }
  std::printf("%s at t = %.3g between %s and %s (PSNR and SSIM inside the union of the silhouettes)\n",
              a.truth.c_str(), a.t, a.key_a.c_str(), a.key_b.c_str());
  std::printf("%-22s %8s %9s %8s %10s\n", "method", "IoU", "PSNR dB", "SSIM", "edge CD px");
  for (const auto& [method, s] : rows)
    std::printf("%-22s %8.4f %9.2f %8.4f %10.3f\n", method.c_str(), s.iou, s.psnr, s.ssim, s.edge_chamfer);
}

struct TweenEvalArguments {
  std::string key_a, key_b, edits, truth;
  double t = 0.5;
  bool json = false;
};

void run_tween_eval(const TweenEvalArguments& a) {
  const pipeline::TweenComparison c = pipeline::compare_tween(a.key_a, a.key_b, a.truth, a.t, a.edits);
  const std::pair<const char*, double> rows[] = {{"celkit (spirals)", c.celkit},
                                                 {"linear trajectories", c.linear},
                                                 {"cross-dissolve", c.dissolve},
                                                 {"nearest key", c.nearest}};
  if (a.json) {
    nlohmann::json doc = {{"key_a", a.key_a}, {"key_b", a.key_b}, {"truth", a.truth}, {"t", a.t},
                          {"strokes_a", c.strokes_a}, {"strokes_b", c.strokes_b}, {"matched", c.matched}};
    for (const auto& [method, cd] : rows) doc["methods"].push_back({{"method", method}, {"chamfer_x1e5", cd}});
    std::printf("%s\n", doc.dump().c_str());
    return;
  }
  std::printf("%s at t = %.3g between %s (%zu strokes) and %s (%zu); %zu matched\n", a.truth.c_str(), a.t,
              a.key_a.c_str(), c.strokes_a, a.key_b.c_str(), c.strokes_b, c.matched);
  std::printf("%-22s %14s\n", "method", "CD (x1e5)");
  for (const auto& [method, cd] : rows) std::printf("%-22s %14.2f\n", method, cd);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  CLI::App* eval = app.add_subcommand("eval", "Measure results against ground truth");
  eval->require_subcommand(1);
  CLI::App* segment = eval->add_subcommand("segment", "Masks against true masks: IoU per frame, mean, minimum");
  auto args = std::make_shared<SegmentEvalArguments>();
  segment->add_option("--masks", args->masks, "Folder of masks, or a library folder (uses its masks/)")->required();
  segment->add_option("--truth", args->truth, "Folder of true masks, matched by file stem")->required();
  segment->add_option("--threshold", args->threshold, "List frames with IoU below this")->capture_default_str();
  segment->add_flag("--json", args->json, "Print one JSON object instead of text");
  segment->callback([args] { run_segment_eval(*args); });

  CLI::App* vec = eval->add_subcommand(
      "vectorize",
      "A stroke graph against vector ground truth (SVG centrelines), with the plain thinning skeleton in the same "
      "run: Chamfer distance both ways (px), junction and end precision and recall, stroke count ratio");
  auto v = std::make_shared<VectorizeEvalArguments>();
  vec->add_option("--scan", v->scan, "The line art")->required()->check(CLI::ExistingFile);
  vec->add_option("--truth", v->truth, "SVG of the true centrelines (its viewBox is scaled onto the scan)")
      ->required()
      ->check(CLI::ExistingFile);
  vec->add_option("--graph", v->graph, "celkit's stroke graph (default: vectorize the scan now)")->check(CLI::ExistingFile);
  vec->add_option("--radius", v->radius, "Match junctions and ends within this many px")->capture_default_str();
  vec->add_flag("--visible-only", v->visible_only,
                "Keep only the truth within 2 px of the scan's ink (truth that includes hidden strokes)");
  vec->add_flag("--json", v->json, "Print one JSON object instead of text");
  vec->callback([v] { run_vectorize_eval(*v); });

  CLI::App* ib = eval->add_subcommand(
      "inbetween",
      "A raster inbetween against the true frame held out between the keys, with the baselines in the same run "
      "(nearest key, cross-dissolve, SDF blend + dissolve, DIS optical-flow midpoint): silhouette IoU, PSNR and SSIM "
      "inside the union of the silhouettes, Chamfer distance of the edges");
  auto i = std::make_shared<InbetweenEvalArguments>();
  ib->add_option("key_a", i->key_a, "Key A image (a cutout)")->required()->check(CLI::ExistingFile);
  ib->add_option("key_b", i->key_b, "Key B image")->required()->check(CLI::ExistingFile);
  ib->add_option("--layers-a", i->layers_a, "Key A's layer partition")->required()->check(CLI::ExistingFile);
  ib->add_option("--layers-b", i->layers_b, "Key B's layer partition")->required()->check(CLI::ExistingFile);
  ib->add_option("--layer-names", i->names, "JSON naming the layers, with an optional paint_order")
      ->check(CLI::ExistingFile);
  ib->add_option("--edits", i->edits, "Edits JSON: per layer ICP point pairs and constraint points")
      ->check(CLI::ExistingFile);
  ib->add_option("--truth", i->truth, "The true frame at t (a cutout)")->required()->check(CLI::ExistingFile);
  ib->add_option("--t", i->t, "Where the true frame lies between the keys")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  ib->add_flag("--json", i->json, "Print one JSON object instead of text");
  ib->callback([i] { run_inbetween_eval(*i); });

  CLI::App* tw = eval->add_subcommand(
      "tween",
      "A vector inbetween against the line art held out between the keys, with the baselines in the same run (linear "
      "trajectories on the same correspondence, cross-dissolve of the key rasters, nearest key): AnimeInbet's "
      "Chamfer distance x 1e5");
  auto w = std::make_shared<TweenEvalArguments>();
  tw->add_option("key_a", w->key_a, "Key A: .json stroke graph, .svg centrelines, or a scan")->required()->check(CLI::ExistingFile);
  tw->add_option("key_b", w->key_b, "Key B")->required()->check(CLI::ExistingFile);
  tw->add_option("--truth", w->truth, "The true line art at t")->required()->check(CLI::ExistingFile);
  tw->add_option("--t", w->t, "Where the true drawing lies between the keys")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  tw->add_option("--edits", w->edits, "Edits JSON, as for celkit tween")->check(CLI::ExistingFile);
  tw->add_flag("--json", w->json, "Print one JSON object instead of text");
  tw->callback([w] { run_tween_eval(*w); });
}

}  // namespace celkit::cli
