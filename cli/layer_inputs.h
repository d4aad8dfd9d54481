#pragma once
// The inputs `celkit contour` and `celkit inbetween` share: two keys, their layer partitions,
// names, edits, timing, and the contour options. One place declares them for both commands.
#include <string>

#include <celkit/contour/layer_inbetween.h>

namespace CLI {
class App;
}

namespace celkit::cli {

struct LayerInputs {
  std::string key_a, key_b, layers_a, layers_b, names, edits, timing = "even:3", output;
  std::string alignment = "best";
  double key_spacing = contour::kDefaultKeySpacing;

  contour::ContourOptions contour_options() const;

  // The inputs every layer job takes (ContourJobOptions, InbetweenJobOptions).
  template <class JobOptions>
  void fill(JobOptions& options) const {
    options.key_a = key_a, options.key_b = key_b;
    options.layers_a = layers_a, options.layers_b = layers_b;
    options.layer_names = names, options.edits = edits;
    options.timing = timing;
    options.output = output;
  }
};

// Adds the positional keys and --layers-a/-b, --layer-names, --timing, --edits, --align,
// --key-spacing, -o to `command`.
void add_layer_inputs(CLI::App* command, LayerInputs& inputs);

}  // namespace celkit::cli
