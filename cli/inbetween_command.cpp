// celkit inbetween KEY_A KEY_B --layers-a LA.png --layers-b LB.png --timing T [--edits E.json] -o OUTDIR
#include <cstdio>
#include <map>

#include <celkit/pipeline/inbetween_job.h>

#include "commands.h"
#include "options.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutInbetween =
    "Raster inbetweens of a character between two keys (de Juan & Bodenheimer Sec. 4): per layer the RBF contour "
    "and the texture of the elastic registration (Navier-Lame) of the keys, composited in paint order; per t an "
    "RGBA image, and a preview strip with an onion skin";

struct InbetweenArguments {
  pipeline::InbetweenJobOptions job;
  ContourChoices contour;
  std::string texture = "blend";
};

void run_inbetween(InbetweenArguments& a) {
  a.job.inbetween.contour = a.contour.contour_options();
  const std::map<std::string, registration::TextureDirection> directions{
      {"closer", registration::TextureDirection::Closer}, {"a-to-b", registration::TextureDirection::AToB},
      {"b-to-a", registration::TextureDirection::BToA}, {"blend", registration::TextureDirection::Blend}};
  a.job.inbetween.direction = directions.at(a.texture);
  a.job.progress = terminal_progress("layers fitted and registered");
  const pipeline::InbetweenJobSummary s = pipeline::run_inbetween_job(a.job);
  std::printf("%zu layers fitted and registered both ways in %.3f s; %zu inbetweens in %.3f s\n", s.layers,
              s.fit_seconds, s.ts.size(), s.render_seconds);
  std::printf("outputs in %s (inbetween_NN.png, manifest.json); look at %s\n", a.job.output.c_str(), s.preview.c_str());
}

}  // namespace

void add_inbetween_command(CLI::App& app) {
  const auto [cmd, args] = add_command<InbetweenArguments>(app, "inbetween", kAboutInbetween, run_inbetween);
  add_layer_job(cmd, args->job, args->contour);
  cmd->add_option("--texture", args->texture,
                  "Which registration fills each contour: blend (both, cross-dissolved at t), closer (by Hausdorff "
                  "distance, the paper's rule), a-to-b (ER1) or b-to-a (ER2)")
      ->check(CLI::IsMember({"closer", "a-to-b", "b-to-a", "blend"}))
      ->capture_default_str();
  add_keep_still(cmd, args->job.inbetween.keep_still);
  registration::ElasticOptions& elastic = args->job.inbetween.elastic;
  cmd->add_option("--mu", elastic.mu, "Lame's mu of the elastic registration")
      ->check(CLI::Range(1e-3, 1e3))
      ->capture_default_str();
  cmd->add_option("--lambda", elastic.lambda, "Lame's lambda of the elastic registration")
      ->check(CLI::Range(0.0, 1e3))
      ->capture_default_str();
}

}  // namespace celkit::cli
