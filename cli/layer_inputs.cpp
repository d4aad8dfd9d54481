#include "layer_inputs.h"

#include <map>

#include <CLI/CLI.hpp>

namespace celkit::cli {

contour::ContourOptions LayerInputs::contour_options() const {
  const std::map<std::string, contour::Alignment> alignments{{"best", contour::Alignment::BestOverlap},
                                                              {"centroid", contour::Alignment::Centroid},
                                                              {"icp", contour::Alignment::Icp},
                                                              {"none", contour::Alignment::None}};
  contour::ContourOptions options;
  options.alignment = alignments.at(alignment);
  options.key_spacing = key_spacing;
  return options;
}

void add_layer_inputs(CLI::App* cmd, LayerInputs& in) {
  cmd->add_option("key_a", in.key_a, "Key A image (a cutout)")->required()->check(CLI::ExistingFile);
  cmd->add_option("key_b", in.key_b, "Key B image")->required()->check(CLI::ExistingFile);
  cmd->add_option("--layers-a", in.layers_a, "Key A's layer partition: label PNG, value k = layer k, 0 = none")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--layers-b", in.layers_b, "Key B's layer partition")->required()->check(CLI::ExistingFile);
  cmd->add_option("--layer-names", in.names,
                  "JSON naming the layers {\"1\": \"head\", ...} with an optional \"paint_order\": [back, ..., front]")
      ->check(CLI::ExistingFile);
  cmd->add_option("--timing", in.timing, "Inbetween times: a list of t in (0,1), even:N or slow-in-out:N")
      ->capture_default_str();
  cmd->add_option("--edits", in.edits, "Edits JSON: per layer ICP point pairs and constraint points")
      ->check(CLI::ExistingFile);
  cmd->add_option("--align", in.alignment,
                  "Layer alignment before the contour fit: centroid (the paper's), icp (rigid, on the contours), none, "
                  "or best (whichever overlaps the keys most)")
      ->check(CLI::IsMember({"best", "centroid", "icp", "none"}))
      ->capture_default_str();
  cmd->add_option("--key-spacing", in.key_spacing, "Distance between the key planes of the implicit surface, px")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("-o,--output", in.output, "Output folder")->required();
}

}  // namespace celkit::cli
