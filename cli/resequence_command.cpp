// celkit resequence LIB --from STEM --to STEM -o OUT [--via STEM...] [--frames N] [--max-jump PX]
//   [--fill N|auto|none] [--background IMG]
#include <cstdio>
#include <string>

#include <celkit/core/error.h>
#include <celkit/pipeline/resequence_job.h>

#include "commands.h"
#include "options.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutResequence =
    "Re-sequence a character library (de Juan & Bodenheimer's Cartoon Textures): the smoothest walk through the "
    "library's neighbour graph from one frame to another, every jump above the threshold filled with raster "
    "inbetweens (contours + elastic registration) so no step of the clip exceeds it; writes the frames, "
    "sequence.json, the embedding map, a contact sheet and an animated preview";

struct ResequenceArguments {
  pipeline::ResequenceOptions job;
  std::string fill = "auto";
};

void parse_fill(ResequenceArguments& a) {
  if (a.fill == "auto") return void(a.job.fill = pipeline::FillMode::Auto);
  if (a.fill == "none") return void(a.job.fill = pipeline::FillMode::None);
  try {
    std::size_t used = 0;
    a.job.fill_count = std::stoi(a.fill, &used);
    if (used == a.fill.size() && a.job.fill_count >= 1 && a.job.fill_count <= 100)
      return void(a.job.fill = pipeline::FillMode::Count);
  } catch (const std::exception&) {
  }
  throw InputError("resequence: --fill takes auto, none or a count of 1 to 100, not " + a.fill);
}

void run_resequence(ResequenceArguments& a) {
  parse_fill(a);
  a.job.progress = terminal_progress("resequence (steps filled)");
  const pipeline::ResequenceSummary s = pipeline::run_resequence_job(a.job);
  std::printf("%zu frames: %zu from the library, %zu inbetweens; %zu jumps above %.2f px, %zu filled\n", s.frames,
              s.library_frames, s.inbetweens, s.jumps, s.max_jump, s.filled);
  std::printf("largest step on the output %.2f px; index %.2f s, fill %.2f s, write %.2f s\n", s.largest_step,
              s.index_seconds, s.fill_seconds, s.write_seconds);
  if (a.job.frames > 0 && s.frames > static_cast<std::size_t>(a.job.frames)) {
    const std::size_t more = s.frames - a.job.frames;
    std::printf("%zu frame%s more than --frames %d: steps still above %.2f px on the output were halved\n", more,
                more == 1 ? "" : "s", a.job.frames, s.max_jump);
  }
  for (const std::string& p : s.problems) std::printf("not filled: %s\n", p.c_str());
  std::printf("outputs in %s; look at %s and %s\n", a.job.output.c_str(), (a.job.output / "map.png").c_str(),
              (a.job.output / "preview.gif").c_str());
}

}  // namespace

void add_resequence_command(CLI::App& app) {
  const auto [command, a] = add_command<ResequenceArguments>(app, "resequence", kAboutResequence, run_resequence);
  pipeline::ResequenceOptions& o = a->job;
  command->add_option("library", o.library, "The library folder (celkit library build)")->required();
  command->add_option("--from", o.from, "The first frame's stem")->required();
  command->add_option("--to", o.to, "The last frame's stem")->required();
  command->add_option("--via", o.via, "Waypoints the walk passes, in order");
  add_output_folder(command, o.output);
  command->add_option("--frames", o.frames, "Length of the clip, inbetweens included (default: the smoothest walk)")
      ->check(CLI::Range(2, 100000));
  command->add_option("--max-jump", o.max_jump,
                      "Largest step in px between clip frames (Hausdorff distance between silhouettes); default: the "
                      "90th percentile of the library's consecutive-frame steps")
      ->check(CLI::PositiveNumber);
  command->add_option("--fill", a->fill,
                      "Inbetweens for a jump above the threshold: auto (enough that no step exceeds it), N, or none")
      ->capture_default_str();
  command->add_option("--background", o.background, "Image behind the preview (default: neutral grey)");
  command->add_option("--fps", o.fps, "The preview's frame rate")->check(CLI::Range(1, 60))->capture_default_str();
  add_library_index_options(command, o.index);
}

}  // namespace celkit::cli
