// celkit demo [-o OUTDIR] [--data DIR] [--jobs N]: the main job on the demo data, end to end.
#include <cstdio>

#include <celkit/pipeline/demo_job.h>

#include "commands.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutDemo =
    "Run celkit's jobs on the demo data in data/ and write what to look at";

void run_demo(pipeline::DemoJobOptions& o) {
  o.say = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
  o.library_progress = terminal_progress("      library");
  pipeline::run_demo_job(o);
  const auto at = [&](const char* path) { return (o.output / path).string(); };
  std::printf("done. Look at %s (frame | mask overlay | cutout), %s (keys, inbetween contours, onion skin), %s\n"
              "(keys, RGBA inbetweens, onion skin), %s (strokes on the line art: junctions red, ends blue,\n"
              "corners green), %s (vector inbetweens over the keys, trajectories in green), %s (the boil\n"
              "calmed, animated), %s (the library's embedding and the new clip's walk) and %s (the new\n"
              "clip); everything is listed in %s\n",
              at("kid_library/contact_sheet.png").c_str(), at("kid_contour/overlay.png").c_str(),
              at("kid_inbetween/preview.png").c_str(), at("kid_vector/frame_0000_overlay.png").c_str(),
              at("kid_tween/onion.png").c_str(), at("kid_calm/preview.gif").c_str(), at("kid_resequence/map.png").c_str(),
              at("kid_resequence/preview.gif").c_str(), at("manifest.json").c_str());
}

}  // namespace

void add_demo_command(CLI::App& app, const std::string& default_data_dir) {
  const auto [demo, o] = add_command<pipeline::DemoJobOptions>(app, "demo", kAboutDemo, run_demo);
  o->data = default_data_dir;
  demo->add_option("-o,--output", o->output, "Output folder")->capture_default_str();
  demo->add_option("--data", o->data, "The demo data folder (the repository's data/)")->capture_default_str();
  demo->add_option("-j,--jobs", o->jobs, "Frames in parallel (0 = all cores)")->check(CLI::Range(0, 256));
}

}  // namespace celkit::cli
