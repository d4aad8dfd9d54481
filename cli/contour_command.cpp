// celkit contour KEY_A KEY_B --layers-a LA.png --layers-b LB.png --timing T -o OUTDIR
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include <celkit/pipeline/contour_job.h>

#include "commands.h"
#include "layer_inputs.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

void run_contour(const LayerInputs& a) {
  pipeline::ContourJobOptions options;
  a.fill(options);
  options.contour = a.contour_options();
  options.progress = terminal_progress("layers fitted");
  const pipeline::ContourJobSummary s = pipeline::run_contour_job(options);
  std::printf("%zu layers fitted in %.3f s; %zu inbetweens sliced in %.3f s\n", s.layers, s.fit_seconds, s.ts.size(),
              s.slice_seconds);
  std::printf("outputs in %s (labels_NN.png, contours_NN.json/.svg, manifest.json); look at %s\n", a.output.c_str(),
              s.overlay.c_str());
}

}  // namespace

void add_contour_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "contour",
      "Inbetween the silhouettes of a character's layers between two keys (RBF implicit surface, marching cubes, "
      "slicing; de Juan & Bodenheimer Sec. 4.1-4.2): per t a label image, contour polylines (JSON, SVG) and an "
      "overlay sheet");
  auto args = std::make_shared<LayerInputs>();
  add_layer_inputs(cmd, *args);
  cmd->callback([args] { run_contour(*args); });
}

}  // namespace celkit::cli
