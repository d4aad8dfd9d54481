// The edits of celkit contour (contour/layer_edits.h).
#include <celkit/contour/layer_edits.h>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  fuzz::expect_clean([&] { contour::read_layer_edits(fuzz::input_file(data, size, "edits.json")); });
  return 0;
}
