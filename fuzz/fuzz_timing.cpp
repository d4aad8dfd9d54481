// Timing charts (core/timing.h): "0.25,0.5", "even:N", "slow-in-out:N".
#include <string_view>

#include <celkit/core/timing.h>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  fuzz::expect_clean([&] {
    for (double t : parse_timing(std::string_view(reinterpret_cast<const char*>(data), size)))
      if (!(t > 0 && t < 1)) __builtin_trap();  // the contract: every t in (0, 1)
  });
  return 0;
}
