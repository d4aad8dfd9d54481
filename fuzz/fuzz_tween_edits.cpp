// The edits of celkit tween (tween/tween_edits.h).
#include <celkit/tween/tween_edits.h>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  fuzz::expect_clean([&] { tween::read_tween_edits(fuzz::input_file(data, size, "edits.json")); });
  return 0;
}
