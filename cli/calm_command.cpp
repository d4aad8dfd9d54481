// celkit calm FRAME... -o OUT [--reduction R | --reductions R1,R2,...] [--window W | --keys STEM,...]
//   [--timing even|slow-in-out]; and celkit eval calm --frames DIR --truth DIR [--json]
#include <cstdio>

#include <nlohmann/json.hpp>

#include <celkit/pipeline/calm_job.h>
#include <celkit/pipeline/evaluate_calm.h>

#include "commands.h"
#include "options.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutCalm =
    "Temporal noise control for sketchy (boiling) animation (Noris et al.): a noise-free sequence inbetweened "
    "from representative frames (motion extraction on the strokes' distance fields, Hausdorff stroke matching, "
    "BetweenIT's stroke interpolation), then each frame interpolated towards its noise-free counterpart by the "
    "reduction asked for: 0 is the input, 1 noise-free. Frames are stroke-graph JSONs, SVG centrelines or line-art "
    "rasters (vectorized on the way), or one folder of them";

constexpr const char* kAboutCalmEval =
    "Score calm against the clean frames: per method and reduction, the temporal noise (mean AnimeInbet Chamfer "
    "distance x1e5 between consecutive frames, beside the truth's own) and the fidelity (the mean distance of each "
    "frame to its clean one); neighbourhood averaging and the temporal median of the rasters in the same run";

struct CalmArguments {
  pipeline::CalmJobOptions job;
  std::string timing = "even";
};

struct CalmEvalArguments {
  std::vector<std::filesystem::path> frames;
  std::filesystem::path truth;
  calm::CalmOptions calm;
  std::string timing = "even";
  bool json = false;
};

calm::Timing timing_of(const std::string& name) { return name == "slow-in-out" ? calm::Timing::slow_in_out : calm::Timing::even; }

void run_calm(CalmArguments& a) {
  a.job.calm.timing = timing_of(a.timing);
  a.job.progress = terminal_progress("calm (frames)");
  const pipeline::CalmJobSummary s = pipeline::run_calm_job(a.job);
  std::printf("%zu frames, %zu representative; read in %.2f s, calmed in %.2f s (%.3f s a frame and reduction), "
              "written in %.2f s\n",
              s.frames, s.representatives.size(), s.read_seconds, s.calm_seconds,
              s.calm_seconds / static_cast<double>(s.frames * a.job.reductions.size()), s.write_seconds);
  std::printf("outputs in %s (reduction_RRR/, manifest.json); look at %s and %s\n", a.job.output.c_str(),
              s.onion.c_str(), s.preview.c_str());
}

void run_calm_eval(CalmEvalArguments& a) {
  a.calm.timing = timing_of(a.timing);
  const pipeline::CalmComparison c = pipeline::compare_calm(a.frames, a.truth, a.calm, terminal_progress("calm (frames)"));
  if (a.json) return (void)std::printf("%s\n", pipeline::to_json(c).dump().c_str());
  std::printf("%zu frames; the truth's own temporal noise %.3f; celkit %.3f s a frame\n", c.frames, c.truth_noise,
              c.calm_seconds_per_frame);
  std::printf("%-26s %10s %16s %14s\n", "method", "reduction", "noise (x1e5)", "fidelity");
  for (const pipeline::CalmScore& s : c.scores) {
    const std::string reduction = s.reduction >= 0 ? std::to_string(static_cast<int>(100 * s.reduction + 0.5)) + " %" : "";
    std::printf("%-26s %10s %16.3f %14.3f\n", s.method.c_str(), reduction.c_str(), s.noise, s.fidelity);
  }
}

// --window, --centring and --timing, which both commands take.
void add_sampling(CLI::App* cmd, calm::CalmOptions& calm, std::string& timing) {
  cmd->add_option("--window", calm.sampling.window, "Uniform sampling: every W-th frame is representative")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--centring", calm.centring_radius,
                  "Centre each representative frame on its boil over the frames within this many of it (0: keep "
                  "them as drawn, as the paper does)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--timing", timing, "Time inside each interval: even (the paper's) or slow-in-out")
      ->check(CLI::IsMember({"even", "slow-in-out"}))
      ->capture_default_str();
}

}  // namespace

void add_calm_command(CLI::App& app) {
  const auto [cmd, a] = add_command<CalmArguments>(app, "calm", kAboutCalm, [](CalmArguments& a) { run_calm(a); });
  cmd->add_option("frames", a->job.frames, "The sequence's frames (files in order, or one folder)")->required();
  auto* one = cmd->add_option("--reduction", a->job.reductions, "Noise reduction in [0, 1] (1: noise-free)")
                  ->check(CLI::Range(0.0, 1.0))
                  ->expected(1);
  cmd->add_option("--reductions", a->job.reductions, "Several reductions, comma-separated (e.g. 0,0.5,1)")
      ->check(CLI::Range(0.0, 1.0))
      ->delimiter(',')
      ->excludes(one);
  add_sampling(cmd, a->job.calm, a->timing);
  cmd->add_option("--keys", a->job.keys, "Representative frames by stem (comma-separated), instead of --window")
      ->delimiter(',')
      ->excludes("--window");
  cmd->add_option("--edits", a->job.edits, "Edits JSON: motion pins between representative frames (see the README)")
      ->check(CLI::ExistingFile);
  add_output_folder(cmd, a->job.output);
}

void add_calm_eval(CLI::App& eval) {
  const auto [cmd, a] = add_command<CalmEvalArguments>(eval, "calm", kAboutCalmEval, [](CalmEvalArguments& a) { run_calm_eval(a); });
  cmd->add_option("--frames", a->frames, "The sketchy sequence (a folder, or files in order)")->required();
  cmd->add_option("--truth", a->truth, "Folder of the clean frames, matched by file stem")->required()->check(CLI::ExistingDirectory);
  add_sampling(cmd, a->calm, a->timing);
  add_json_flag(cmd, a->json);
}

}  // namespace celkit::cli
