// celkit contour KEY_A KEY_B --layers-a LA.png --layers-b LB.png --timing T -o OUTDIR
#include <cstdio>
#include <map>
#include <memory>

#include <CLI/CLI.hpp>

#include <celkit/pipeline/contour_job.h>

#include "commands.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

struct ContourArguments {
  std::string key_a, key_b, layers_a, layers_b, names, edits, timing = "even:3", output;
  std::string alignment = "best";
  double key_spacing = contour::kDefaultKeySpacing;
};

void run_contour(const ContourArguments& a) {
  pipeline::ContourJobOptions options;
  options.key_a = a.key_a, options.key_b = a.key_b;
  options.layers_a = a.layers_a, options.layers_b = a.layers_b;
  options.layer_names = a.names, options.edits = a.edits;
  options.timing = a.timing;
  options.output = a.output;
  const std::map<std::string, contour::Alignment> alignments{{"best", contour::Alignment::BestOverlap},
                                                              {"centroid", contour::Alignment::Centroid},
                                                              {"icp", contour::Alignment::Icp},
                                                              {"none", contour::Alignment::None}};
  options.contour.alignment = alignments.at(a.alignment);
  options.contour.key_spacing = a.key_spacing;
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
  auto args = std::make_shared<ContourArguments>();
  cmd->add_option("key_a", args->key_a, "Key A image (a cutout)")->required()->check(CLI::ExistingFile);
  cmd->add_option("key_b", args->key_b, "Key B image")->required()->check(CLI::ExistingFile);
  cmd->add_option("--layers-a", args->layers_a, "Key A's layer partition: label PNG, value k = layer k, 0 = none")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--layers-b", args->layers_b, "Key B's layer partition")->required()->check(CLI::ExistingFile);
  cmd->add_option("--layer-names", args->names,
                  "JSON naming the layers {\"1\": \"head\", ...} with an optional \"paint_order\": [back, ..., front]")
      ->check(CLI::ExistingFile);
  cmd->add_option("--timing", args->timing, "Inbetween times: a list of t in (0,1), even:N or slow-in-out:N")
      ->capture_default_str();
  cmd->add_option("--edits", args->edits, "Edits JSON: per layer ICP point pairs and constraint points")
      ->check(CLI::ExistingFile);
  cmd->add_option("--align", args->alignment,
                  "Layer alignment before the fit: centroid (the paper's), icp (rigid, on the contours), none, or "
                  "best (whichever overlaps the keys most)")
      ->check(CLI::IsMember({"best", "centroid", "icp", "none"}))
      ->capture_default_str();
  cmd->add_option("--key-spacing", args->key_spacing, "Distance between the key planes of the implicit surface, px")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Output folder")->required();
  cmd->callback([args] { run_contour(*args); });
}

}  // namespace celkit::cli
