// The segmentation model (segment/segmentation_model.h): celkit's JSON around libsvm's model text.
#include <celkit/segment/segmentation_model.h>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  fuzz::expect_clean([&] { segment::load_model(fuzz::input_file(data, size, "model.json")); });
  return 0;
}
