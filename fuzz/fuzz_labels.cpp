// Training labels (segment/labels.h): a JSON of points or a scribble image; the first byte picks
// which.
#include <celkit/segment/labels.h>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  if (size < 1) return 0;
  const std::string name = data[0] % 2 ? "labels.json" : "labels.png";
  fuzz::expect_clean([&] { segment::read_labels(fuzz::input_file(data + 1, size - 1, name), cv::Size(64, 48)); });
  return 0;
}
