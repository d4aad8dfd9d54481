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
};

// Adds the positional keys and --layers-a/-b, --layer-names, --timing, --edits, --align,
// --key-spacing, -o to `command`.
void add_layer_inputs(CLI::App* command, LayerInputs& inputs);

}  // namespace celkit::cli
