// celkit library build --model MODEL.json -o OUTDIR FRAME... | DIR [--jobs N] [--force]
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>
#include <celkit/pipeline/build_library.h>

#include "commands.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

struct BuildArguments {
  std::string model, output;
  std::vector<std::string> frames;
  int jobs = 0;
  bool force = false, largest_only = false, libsvm = false;
  double min_area = -1, keep_holes_above = -1;
};

void run_build(const BuildArguments& a) {
  pipeline::LibraryBuildOptions options;
  options.model = a.model;
  options.output = a.output;
  options.frames = expand_frame_arguments(a.frames);
  options.jobs = a.jobs;
  options.force = a.force;
  options.morphology.largest_only = a.largest_only;
  options.morphology.min_area = a.min_area;
  options.morphology.keep_holes_above = a.keep_holes_above;
  options.classification = a.libsvm ? segment::Classification::Libsvm : segment::Classification::Tabulated;
  options.progress = terminal_progress("library");
  const pipeline::LibraryBuildSummary s = pipeline::build_library(options);
  std::printf("%zu frames: %zu built, %zu already done, %zu failed, %zu flagged for a look; %.2f s\n", s.frames,
              s.built, s.skipped, s.failed, s.flagged, s.seconds);
  std::printf("outputs in %s (masks/, cutouts/, manifest.json, contact_sheet.png)\n", a.output.c_str());
  if (s.failed)
    throw InputError(std::to_string(s.failed) + " of " + std::to_string(s.frames) +
                     " frames failed; their errors are in " + (options.output / "manifest.json").string());
}

}  // namespace

void add_library_command(CLI::App& app) {
  CLI::App* library = app.add_subcommand("library", "Character library: masks, cutouts and a manifest");
  library->require_subcommand(1);
  CLI::App* build = library->add_subcommand(
      "build",
      "Segment frames with a model: per frame a mask and an RGBA cutout, a manifest with touch-up flags, a "
      "contact sheet. Resumable: a rerun skips frames already done");
  auto args = std::make_shared<BuildArguments>();
  build->add_option("--model", args->model, "Segmentation model (celkit segment train)")->required();
  build->add_option("-o,--output", args->output, "Output folder")->required();
  build->add_option("frames", args->frames, "Frames: files, folders, or quoted glob patterns, in sequence order")
      ->required();
  build->add_option("-j,--jobs", args->jobs, "Frames in parallel (0 = all cores)")->check(CLI::NonNegativeNumber);
  build->add_flag("--force", args->force, "Redo frames already done");
  build->add_flag("--largest-only", args->largest_only, "Keep only the largest region of each mask");
  build->add_option("--min-area", args->min_area,
                    "Also keep regions of at least this many pixels (default: 10000 px per 720x480 frame, "
                    "scaled to the frame)");
  build->add_option("--keep-holes-above", args->keep_holes_above,
                    "Leave holes of more than this many pixels open (default: fill every hole)");
  build->add_flag("--libsvm", args->libsvm, "Classify with libsvm's svm_predict per pixel (slow; for checking)");
  build->callback([args] { run_build(*args); });
}

}  // namespace celkit::cli
