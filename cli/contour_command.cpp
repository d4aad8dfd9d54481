// celkit contour KEY_A KEY_B --layers-a LA.png --layers-b LB.png --timing T -o OUTDIR
#include <cstdio>

#include <celkit/pipeline/contour_job.h>

#include "commands.h"
#include "options.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutContour =
    "Inbetween the silhouettes of a character's layers between two keys (RBF implicit surface, marching cubes, "
    "slicing; de Juan & Bodenheimer Sec. 4.1-4.2): per t a label image, contour polylines (JSON, SVG) and an "
    "overlay sheet";

struct ContourArguments {
  pipeline::ContourJobOptions job;
  ContourChoices contour;
};

void run_contour(ContourArguments& a) {
  a.job.contour = a.contour.contour_options();
  a.job.progress = terminal_progress("layers fitted");
  const pipeline::ContourJobSummary s = pipeline::run_contour_job(a.job);
  std::printf("%zu layers fitted in %.3f s; %zu inbetweens sliced in %.3f s\n", s.layers, s.fit_seconds, s.ts.size(),
              s.slice_seconds);
  std::printf("outputs in %s (labels_NN.png, contours_NN.json/.svg, manifest.json); look at %s\n",
              a.job.output.c_str(), s.overlay.c_str());
}

}  // namespace

void add_contour_command(CLI::App& app) {
  const auto [cmd, args] = add_command<ContourArguments>(app, "contour", kAboutContour, run_contour);
  add_layer_job(cmd, args->job, args->contour);
}

}  // namespace celkit::cli
