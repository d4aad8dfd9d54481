// Skeleton files of skeletal interpolation (tween/skeleton.h), and the check of key B's rig
// against key A's (the input against itself with its first joint renamed).
#include <celkit/tween/skeleton.h>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  fuzz::expect_clean([&] {
    const tween::Skeleton s = tween::read_skeleton(fuzz::input_file(data, size, "skeleton.json"));
    tween::check_same_rig(s, s, "b.json");
    tween::Skeleton other = s;
    if (!other.joints.empty()) other.joints[0].id += "'";
    tween::check_same_rig(s, other, "b.json");
  });
  return 0;
}
