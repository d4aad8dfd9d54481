// Image decoding through core's reader (OpenImageIO): the first byte picks the format by the
// extension the file gets, the rest is the file. Odd shapes, 0x0, 1xN and huge declared sizes
// must come back as an image or as InputError.
#include <celkit/core/image_io.h>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  if (size < 1) return 0;
  static const char* const kNames[] = {"image.png", "image.tif", "image.jpg", "image.exr", "image.bmp", "image.pnm"};
  const std::string name = kNames[data[0] % std::size(kNames)];
  fuzz::expect_clean([&] {
    const cv::Mat image = read_image(fuzz::input_file(data + 1, size - 1, name));
    if (image.empty() || image.total() > kMaxImagePixels) __builtin_trap();
  });
  return 0;
}
