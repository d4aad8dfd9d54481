// The edits of celkit calm (calm/calm_edits.h): motion pins.
#include <celkit/calm/calm_edits.h>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  fuzz::expect_clean([&] { calm::read_calm_edits(fuzz::input_file(data, size, "edits.json")); });
  return 0;
}
