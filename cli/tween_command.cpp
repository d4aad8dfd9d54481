// celkit tween KEY_A KEY_B --timing T [--edits E.json] -o OUTDIR
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include <celkit/pipeline/tween_job.h>

#include "commands.h"

namespace celkit::cli {
namespace {

struct TweenArguments {
  std::string key_a, key_b, edits, timing, output;
  double spacing = 2.0;
  bool linear = false;
};

void run_tween(const TweenArguments& a) {
  pipeline::TweenJobOptions options;
  options.key_a = a.key_a, options.key_b = a.key_b, options.edits = a.edits;
  options.timing = a.timing, options.output = a.output;
  options.tween.vertex_spacing = a.spacing;
  options.tween.linear = a.linear;
  const pipeline::TweenJobSummary s = pipeline::run_tween_job(options);
  std::printf("%zu of %zu strokes matched to key B's %zu in %d traversal(s), %.3f s; %zu inbetweens in %.3f s\n",
              s.matched, s.strokes_a, s.strokes_b, s.traversals, s.match_seconds, s.ts.size(), s.tween_seconds);
  std::printf("outputs in %s (tween_NN.json/.svg/.png, manifest.json); look at %s\n", a.output.c_str(), s.sheet.c_str());
}

}  // namespace

void add_tween_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "tween",
      "Vector inbetweens of two keys along natural arcs (BetweenIT Sec. 3-4): strokes matched by correspondence "
      "tracing, moved along logarithmic spirals, deformed by intrinsic interpolation and a twister warp. A key is a "
      "stroke-graph JSON, an SVG of centrelines, or a raster scan (vectorized on the way)");
  auto args = std::make_shared<TweenArguments>();
  cmd->add_option("key_a", args->key_a, "Key A: .json stroke graph, .svg centrelines, or a scan")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("key_b", args->key_b, "Key B")->required()->check(CLI::ExistingFile);
  cmd->add_option("--timing", args->timing,
                  "Inbetween times: a list of t in (0,1), even:N or slow-in-out:N (default: the edits' timing, else "
                  "even:3)");
  cmd->add_option("--edits", args->edits,
                  "Edits JSON: seeds, removed matches, lasso, salient points, trajectories, occlusion strokes, a "
                  "breakdown key, timing (see the README)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--vertex-spacing", args->spacing, "Corresponding vertices at most this far apart, px")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--linear", args->linear, "Straight vertex trajectories instead of spirals (the baseline)");
  cmd->add_option("-o,--output", args->output, "Output folder")->required();
  cmd->callback([args] { run_tween(*args); });
}

}  // namespace celkit::cli
