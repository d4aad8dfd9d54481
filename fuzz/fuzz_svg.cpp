// SVG centrelines (core/svg_polylines.h), the reader of SVG keys and of vector truths.
#include <celkit/core/svg_polylines.h>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  fuzz::expect_clean([&] { read_svg_polylines(fuzz::input_file(data, size, "key.svg")); });
  return 0;
}
