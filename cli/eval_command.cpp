// celkit eval segment --masks DIR --truth DIR [--threshold X] [--json]
// celkit eval vectorize --scan S --truth T.svg [--graph G.json] [--visible-only] [--overlay PNG] [--json]
// celkit eval inbetween KEY_A KEY_B --layers-a LA --layers-b LB --truth T [--t 0.5] [--json]
// celkit eval tween KEY_A KEY_B --truth T [--t 0.5] [--edits E] [--skeleton-a SA [--skeleton-b SB]]
//                  [--matcher all|betweenit|kort] [--paths all|spiral|coons] [--seed N] [--translation-unit F] [--json]
// celkit eval match KEY_A KEY_B --labels-a LA --labels-b LB [--seed N] [--translation-unit F] [--json]
// Each evaluation runs in pipeline/; this file parses its options and prints its result.
#include <cstdio>
#include <nlohmann/json.hpp>

#include <celkit/core/image_io.h>
#include <celkit/pipeline/evaluate_inbetween.h>
#include <celkit/pipeline/evaluate_match.h>
#include <celkit/pipeline/evaluate_segmentation.h>
#include <celkit/pipeline/evaluate_tween.h>
#include <celkit/pipeline/evaluate_vectorization.h>
#include <celkit/pipeline/evaluate_vectorization_set.h>

#include "commands.h"
#include "options.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutSegment =
    "Masks against true masks: IoU per frame, mean, minimum; for a library folder, how many of its flagged frames "
    "are truly below the threshold (precision) and how many of those it flagged (recall)";

constexpr const char* kAboutEvalVectorize =
    "A stroke graph against vector ground truth (SVG centrelines), with the plain thinning skeleton in the same "
    "run: Chamfer distance both ways (px), junction and end precision and recall, stroke and line counts against the "
    "truth's; then each drawn again (potrace's outlines too) against the scan: ink IoU, outline Chamfer distance, "
    "AnimeInbet's Chamfer distance x 1e5 against the scan and against its marks on white (its paper and paper noise "
    "taken out)";

constexpr const char* kAboutEvalInbetween =
    "A raster inbetween against the true frame held out between the keys, with the baselines in the same run "
    "(nearest key, cross-dissolve, SDF blend + dissolve, DIS optical-flow midpoint): silhouette IoU, PSNR and SSIM "
    "inside the union of the silhouettes, Chamfer distance of the edges";

constexpr const char* kAboutEvalTween =
    "A vector inbetween against the line art held out between the keys, every matcher and path model in one run "
    "(BetweenIT's spirals, Kort's Coons patches, linear paths on each one's correspondence) with the baselines "
    "(cross-dissolve of the key rasters, nearest key): AnimeInbet's Chamfer distance x 1e5";

constexpr const char* kAboutMatch =
    "Stroke correspondence against true stroke labels (label images whose value per line pixel is the stroke's id): "
    "precision and recall of the matches of Kort's chain matcher and of correspondence tracing (with the proximity "
    "term, and the paper's E alone), in one run; and Kort's Metropolis assignment against the Hungarian algorithm";

void print_json(const nlohmann::json& doc) { std::printf("%s\n", doc.dump().c_str()); }

struct SegmentEvalArguments {
  std::filesystem::path masks, truth;
  double threshold = 0.95;
  bool json = false;
};

void run_segment_eval(const SegmentEvalArguments& a) {
  const pipeline::SegmentationScores s = pipeline::evaluate_segmentation(a.masks, a.truth, a.threshold);
  if (a.json) return print_json(pipeline::to_json(s));
  for (const pipeline::MaskScore& f : s.frames) std::printf("%-32s IoU %.4f\n", f.frame.c_str(), f.iou);
  std::printf("frames %zu  mean IoU %.4f  min IoU %.4f (%s)\n", s.frames.size(), s.mean_iou, s.min_iou,
              s.min_frame.c_str());
  std::printf("below %.3f: %zu frame(s)", s.threshold, s.below.size());
  for (const std::string& f : s.below) std::printf(" %s", f.c_str());
  std::printf("\n");
  if (!s.unmatched.empty()) std::printf("masks without a true mask: %zu\n", s.unmatched.size());
  if (s.flags) {
    const auto percent = [](const std::optional<double>& v) {
      char text[16] = "-";
      if (v) std::snprintf(text, sizeof text, "%.1f %%", *v * 100);
      return std::string(text);
    };
    std::printf("flags: %zu flagged, %zu below %.3f, %zu both: precision %s, recall %s\n", s.flags->flagged,
                s.flags->bad, s.threshold, s.flags->flagged_bad, percent(s.flags->precision()).c_str(),
                percent(s.flags->recall()).c_str());
  }
}

struct VectorizeEvalArguments {
  std::filesystem::path scan, truth, overlay;
  pipeline::VectorizationEvalOptions options;
  bool json = false;
};

// Over folders: a line per key of celkit's figures, then their spread.
void run_vectorize_set_eval(const VectorizeEvalArguments& a) {
  const pipeline::VectorizationSet set = pipeline::compare_vectorization_set(a.scan, a.truth, a.options);
  if (!a.overlay.empty()) {
    std::filesystem::create_directories(a.overlay);
    for (const auto& c : set.keys)
      write_image(a.overlay / (c.scan.stem().string() + "_overlay.png"), pipeline::vectorization_overlay(read_image(c.scan), c));
  }
  if (a.json) return print_json(pipeline::to_json(set));
  std::printf("celkit on %zu keys (%zu scans without an SVG of their stem); matches within %.1f px\n", set.keys.size(),
              set.without_truth.size(), a.options.radius);
  std::printf("%-20s %7s %6s %7s %9s %9s %8s %10s %10s\n", "key", "junc F1", "lines", "purity", "CD->true", "CD<-true",
              "ink IoU", "redraw", "on marks");
  // The columns of celkit_figures, in its order.
  constexpr int widths[] = {7, 6, 7, 9, 9, 8, 10, 10}, digits[] = {3, 2, 3, 3, 3, 4, 3, 3};
  const auto row = [&](const std::string& name, const std::vector<double>& values) {
    std::printf("%-20s", name.c_str());
    for (std::size_t k = 0; k < values.size() && k < std::size(widths); ++k) std::printf(" %*.*f", widths[k], digits[k], values[k]);
    std::printf("\n");
  };
  for (const auto& c : set.keys) {
    std::vector<double> values;
    for (const auto& figure : pipeline::celkit_figures(c)) values.push_back(figure.second);
    row(c.scan.stem().string(), values);
  }
  const auto spread = pipeline::celkit_spread(set);
  using pipeline::Spread;
  for (const auto& [name, field] : {std::pair{"median", &Spread::median}, {"min", &Spread::min}, {"max", &Spread::max}}) {
    std::vector<double> values;
    for (const Spread& s : spread) values.push_back(s.*field);
    row(name, values);
  }
}

void run_vectorize_eval(const VectorizeEvalArguments& a) {
  if (std::filesystem::is_directory(a.scan)) return run_vectorize_set_eval(a);
  const pipeline::VectorizationComparison c = pipeline::compare_vectorization(a.scan, a.truth, a.options);
  if (!a.overlay.empty()) write_image(a.overlay, pipeline::vectorization_overlay(read_image(a.scan), c));
  if (a.json) return print_json(pipeline::to_json(c));
  std::printf("%s against %s: %zu true strokes, %zu junctions, %zu ends; matches within %.1f px\n", a.scan.c_str(),
              a.truth.c_str(), c.truth_strokes, c.truth_junctions, c.truth_ends, a.options.radius);
  std::printf("%-15s %9s %9s %7s %7s %7s %7s %7s %8s %6s %6s %6s %7s\n", "method", "CD->true", "CD<-true", "junc P",
              "junc R", "junc F1", "end P", "end R", "strokes", "ratio", "lines", "ratio", "purity");
  for (const auto& [method, s] : c.methods) {
    std::printf("%-15s %9.3f %9.3f %7.3f %7.3f %7.3f %7.3f %7.3f %8zu %6.2f %6zu %6.2f %7.3f\n", method.c_str(),
                s.chamfer_to_truth, s.chamfer_from_truth, s.junction_precision, s.junction_recall, s.junction_f1(),
                s.end_precision, s.end_recall, s.strokes, s.stroke_ratio(), s.lines, s.line_ratio(), s.line_purity);
  }
  std::printf("drawn again against the scan (strokes antialiased at their widths; potrace's outlines filled):\n");
  std::printf("%-15s %9s %12s %17s %17s\n", "method", "ink IoU", "outline CD", "redraw CD x1e5", "on marks x1e5");
  for (const auto& [method, s] : c.ink) {
    std::printf("%-15s %9.4f %12.3f %17.3f %17.3f\n", method.c_str(), s.iou, s.outline_chamfer, s.redraw_chamfer,
                s.redraw_marks_chamfer);
  }
  if (c.report) {
    std::printf("celkit: line width %.2f px", c.report->line_width);
    if (c.report->lines_per_100_widths > 0) std::printf(", %.2f lines per 100 widths as drawn", c.report->lines_per_100_widths);
    std::printf(": %s", c.report->consolidated ? "consolidated" : "kept as drawn");
    std::printf(", %zu of its lines faint marks\n", c.report->faint_marks);
  }
}

struct InbetweenEvalArguments {
  pipeline::LayerKeyFiles keys;
  ContourChoices contour;
  std::filesystem::path truth;
  double t = 0.5;
  bool keep_still = true;
  bool json = false;
};

void run_inbetween_eval(const InbetweenEvalArguments& a) {
  pipeline::RasterInbetweenOptions options;
  options.contour = a.contour.contour_options();
  options.keep_still = a.keep_still;
  const pipeline::InbetweenComparison c = pipeline::compare_inbetween(a.keys, a.truth, a.t, options);
  if (a.json) return print_json(pipeline::to_json(c));
  std::printf("%s at t = %.3g between %s and %s (PSNR and SSIM inside the union of the silhouettes)\n",
              a.truth.c_str(), a.t, a.keys.key_a.c_str(), a.keys.key_b.c_str());
  std::printf("%-22s %8s %9s %8s %10s\n", "method", "IoU", "PSNR dB", "SSIM", "edge CD px");
  for (const auto& [method, s] : c.methods)
    std::printf("%-22s %8.4f %9.2f %8.4f %10.3f\n", method.c_str(), s.iou, s.psnr, s.ssim, s.edge_chamfer);
}

struct TweenEvalArguments {
  std::filesystem::path key_a, key_b, edits, truth, skeleton_a, skeleton_b;
  std::string matcher = "all", paths = "all";
  std::uint64_t seed = 1;
  double t = 0.5;
  std::optional<double> translation_unit;
  bool json = false;
};

void run_tween_eval(const TweenEvalArguments& a) {
  pipeline::TweenMethods methods;
  methods.betweenit = a.matcher != "kort" && a.paths != "coons";
  methods.kort = a.matcher != "betweenit" && a.paths != "spiral";
  methods.seed = a.seed, methods.translation_unit = a.translation_unit;
  pipeline::TweenComparison c = pipeline::compare_tween(a.key_a, a.key_b, a.truth, a.t, a.edits, a.skeleton_a, a.skeleton_b, methods);
  if (a.json) return print_json(pipeline::to_json(c));
  std::printf("%s at t = %.3g between %s (%zu strokes) and %s (%zu)", a.truth.c_str(), a.t, a.key_a.c_str(), c.strokes_a,
              a.key_b.c_str(), c.strokes_b);
  if (c.betweenit) std::printf("; betweenit matched %zu", c.matched);
  if (c.kort_coons) std::printf("; kort matched %zu (by chains)", c.kort_matched);
  std::printf("\n");
  const bool ink = !c.key_ink.empty();
  std::printf("%-22s %14s%s\n", "method", "CD (x1e5)", ink ? "   with the scans' ink" : "");
  for (const auto& [method, cd] : c.methods()) {
    std::printf("%-22s %14.2f", method.c_str(), cd);
    if (const auto it = c.key_ink.find(method); it != c.key_ink.end()) std::printf(" %22.2f", it->second);
    std::printf("\n");
  }
}

struct MatchEvalArguments {
  std::filesystem::path key_a, key_b, labels_a, labels_b;
  std::uint64_t seed = 1;
  std::optional<double> translation_unit;
  bool json = false;
};

void run_match_eval(const MatchEvalArguments& a) {
  kort::KortOptions kort;
  kort.seed = a.seed, kort.translation_scale = a.translation_unit;
  const pipeline::MatchComparison c = pipeline::compare_matchers(a.key_a, a.key_b, a.labels_a, a.labels_b, kort);
  if (a.json) return print_json(pipeline::to_json(c));
  std::printf("%s (%zu strokes, %zu chains) against %s (%zu, %zu), true ids from %s and %s\n", a.key_a.c_str(), c.strokes_a,
              c.chains_a, a.key_b.c_str(), c.strokes_b, c.chains_b, a.labels_a.c_str(), a.labels_b.c_str());
  std::printf("%-16s %9s %9s %8s %7s %10s %8s %9s\n", "matcher", "labelled", "possible", "matched", "right", "precision",
              "recall", "seconds");
  for (const pipeline::MatcherScore& s : c.matchers) {
    std::printf("%-16s %9zu %9zu %8zu %7zu %10.3f %8.3f %9.3f\n", s.matcher.c_str(), s.labelled, s.possible, s.matched,
                s.right, s.precision, s.recall, s.seconds);
  }
  const auto& k = c.kort;
  std::printf("kort assignment, %zu round(s) (%zu matches after the first): %zu chain pairs allowed, %zu forbidden by the "
              "rules, %zu optimised\n", k.rounds, k.later_rounds_matched, k.allowed, k.forbidden, k.optimised);
  std::printf("  translation unit %.4f of the diagonal (residual motion %.1f px)\n", k.translation_unit, k.residual_motion_px);
  std::printf("  metropolis (seed %llu): cost %.4f, %zu matched\n", static_cast<unsigned long long>(a.seed), k.metropolis_cost,
              k.metropolis_matched);
  std::printf("  hungarian (one-assignment rules only): cost %.4f, %zu matched, %d pairs break a two-assignment rule; "
              "%zu assignments agree\n", k.hungarian_cost, k.hungarian_matched, k.hungarian_incompatible, k.agreeing);
}

// --truth (an existing file), --t in [0, 1] and --json, which every held-out-frame evaluation takes.
void add_truth_at_t(CLI::App* cmd, std::filesystem::path& truth, const std::string& what, double& t, bool& json) {
  cmd->add_option("--truth", truth, what)->required()->check(CLI::ExistingFile);
  cmd->add_option("--t", t, "Where the truth lies between the keys")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  add_json_flag(cmd, json);
}

void add_segment_eval(CLI::App* eval) {
  const auto [cmd, a] = add_command<SegmentEvalArguments>(*eval, "segment", kAboutSegment, run_segment_eval);
  cmd->add_option("--masks", a->masks, "Folder of masks, or a library folder (uses its masks/)")->required();
  cmd->add_option("--truth", a->truth, "Folder of true masks, matched by file stem")->required();
  cmd->add_option("--threshold", a->threshold, "List frames with IoU below this")->capture_default_str();
  add_json_flag(cmd, a->json);
}

void add_vectorize_eval(CLI::App* eval) {
  const auto [cmd, a] = add_command<VectorizeEvalArguments>(*eval, "vectorize", kAboutEvalVectorize, run_vectorize_eval);
  cmd->add_option("--scan", a->scan, "The line art, or a folder of keys: each scored against the SVG of its stem in --truth, with the spread")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--truth", a->truth, "SVG of the true centrelines (its viewBox is scaled onto the scan), or a folder of them")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--graph", a->options.graph, "celkit's stroke graph (default: vectorize the scan now)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--radius", a->options.radius, "Match junctions and ends within this many px")->capture_default_str();
  cmd->add_flag("--visible-only", a->options.visible_only,
                "Keep only the truth within 2 px of the scan's ink (truth that includes hidden strokes)");
  cmd->add_option("--overlay", a->overlay,
                  "Also write this PNG (over folders: this folder of STEM_overlay.png): the truth (grey) under "
                  "celkit's strokes, true junctions and ends found (green) or missed (orange), celkit's that match "
                  "nothing (red)");
  add_consolidate_options(cmd, a->options.consolidate);
  add_json_flag(cmd, a->json);
}

void add_inbetween_eval(CLI::App* eval) {
  const auto [cmd, a] = add_command<InbetweenEvalArguments>(*eval, "inbetween", kAboutEvalInbetween, run_inbetween_eval);
  add_layer_inputs(cmd, a->keys, a->contour);
  add_truth_at_t(cmd, a->truth, "The true frame at t (a cutout)", a->t, a->json);
  add_keep_still(cmd, a->keep_still);
}

void add_tween_eval(CLI::App* eval) {
  const auto [cmd, a] = add_command<TweenEvalArguments>(*eval, "tween", kAboutEvalTween, run_tween_eval);
  add_keys(cmd, a->key_a, a->key_b, ".json stroke graph, .svg centrelines, or a scan");
  add_truth_at_t(cmd, a->truth, "The true line art at t", a->t, a->json);
  cmd->add_option("--edits", a->edits, "Edits JSON, as for celkit tween")->check(CLI::ExistingFile);
  add_skeleton_options(cmd, a->skeleton_a, a->skeleton_b);
  cmd->add_option("--matcher", a->matcher, "The matchers to compare: all, betweenit or kort")
      ->check(CLI::IsMember({"all", "betweenit", "kort"}))
      ->capture_default_str();
  cmd->add_option("--paths", a->paths, "Keep only the matchers with these paths: all, spiral (betweenit), coons (kort); "
                                       "linear trajectories run beside either")
      ->check(CLI::IsMember({"all", "spiral", "coons"}))
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of Kort's Metropolis optimisation")->capture_default_str();
  add_translation_unit(cmd, a->translation_unit);
}

void add_match_eval(CLI::App* eval) {
  const auto [cmd, a] = add_command<MatchEvalArguments>(*eval, "match", kAboutMatch, run_match_eval);
  add_keys(cmd, a->key_a, a->key_b, ".json stroke graph, .svg centrelines, or a scan");
  cmd->add_option("--labels-a", a->labels_a, "Key A's stroke labels (grey: the stroke id; colour: one per stroke)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--labels-b", a->labels_b, "Key B's stroke labels")->required()->check(CLI::ExistingFile);
  cmd->add_option("--seed", a->seed, "Seed of Kort's Metropolis optimisation")->capture_default_str();
  add_translation_unit(cmd, a->translation_unit);
  add_json_flag(cmd, a->json);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  CLI::App* eval = app.add_subcommand("eval", "Measure results against ground truth");
  eval->require_subcommand(1);
  add_segment_eval(eval);
  add_vectorize_eval(eval);
  add_inbetween_eval(eval);
  add_tween_eval(eval);
  add_match_eval(eval);
  add_calm_eval(*eval);
  add_repair_eval(*eval);
}

}  // namespace celkit::cli
