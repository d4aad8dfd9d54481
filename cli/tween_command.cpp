// celkit tween KEY_A KEY_B --timing T [--edits E.json] [--matcher betweenit|kort] [--paths spiral|coons|linear]
//              [--skeleton-a SA.json [--skeleton-b SB.json]] -o OUTDIR
#include <cstdio>

#include <celkit/pipeline/tween_job.h>

#include "commands.h"
#include "options.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutTween =
    "Vector inbetweens of two keys along natural arcs (BetweenIT Sec. 3-4): strokes matched by correspondence "
    "tracing, moved along logarithmic spirals, deformed by intrinsic interpolation and a twister warp. A key is a "
    "stroke-graph JSON, an SVG of centrelines, or a raster scan (vectorized on the way). With --matcher kort, "
    "Kort's matcher instead: stroke chains, relation rules, the lowest-cost assignment, Coons-patch paths";

struct TweenArguments {
  pipeline::TweenJobOptions job;
  MatcherChoices matcher;
};

void run_tween(TweenArguments& arguments) {
  arguments.matcher.apply(arguments.job);
  const pipeline::TweenJobOptions& o = arguments.job;
  const pipeline::TweenJobSummary s = pipeline::run_tween_job(o);
  if (o.matcher == pipeline::Matcher::kort) {
    std::printf("%zu of %zu strokes matched to key B's %zu by their chains, %.3f s; %zu inbetweens in %.3f s\n", s.matched,
                s.strokes_a, s.strokes_b, s.match_seconds, s.ts.size(), s.tween_seconds);
  } else {
    std::printf("%zu of %zu strokes matched to key B's %zu in %d traversal(s), %.3f s; %zu inbetweens in %.3f s\n",
                s.matched, s.strokes_a, s.strokes_b, s.traversals, s.match_seconds, s.ts.size(), s.tween_seconds);
  }
  if (!o.skeleton_a.empty() && o.skeleton_b.empty()) std::printf("key B's skeleton fitted: %s\n", (o.output / "skeleton_b.json").c_str());
  std::printf("outputs in %s (tween_NN.json/.svg/.png, manifest.json); look at %s\n", o.output.c_str(), s.sheet.c_str());
}

}  // namespace

void add_tween_command(CLI::App& app) {
  const auto [cmd, arguments] = add_command<TweenArguments>(app, "tween", kAboutTween, run_tween);
  pipeline::TweenJobOptions* o = &arguments->job;
  add_keys(cmd, o->key_a, o->key_b, ".json stroke graph, .svg centrelines, or a scan");
  add_timing(cmd, o->timing, "the edits' timing, else even:3");
  cmd->add_option("--edits", o->edits,
                  "Edits JSON: seeds, removed matches, lasso, salient points, trajectories, occlusion strokes, a "
                  "breakdown key, timing; for Kort groups, rules_off, paths, remove_paths (see the README)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--vertex-spacing", o->tween.vertex_spacing, "Corresponding vertices at most this far apart, px")
      ->check(CLI::Range(0.05, 100.0))
      ->capture_default_str();
  add_skeleton_options(cmd, o->skeleton_a, o->skeleton_b);
  add_matcher_options(cmd, arguments->matcher);
  cmd->add_flag("--linear", o->tween.linear, "Straight vertex trajectories instead of spirals (the baseline; as --paths linear)")
      ->excludes("--skeleton-a");
  cmd->add_option_function<std::string>(
         "--draw", [o](const std::string& v) { o->draw_strokes = v == "strokes"; },
         "The PNGs: ink (when both keys are scans, each inbetween drawn with their own ink, carried along the strokes) "
         "or strokes (the vector inbetween drawn as the keys look)")
      ->check(CLI::IsMember({"ink", "strokes"}))
      ->default_str("ink");
  add_output_folder(cmd, o->output);
}

}  // namespace celkit::cli
