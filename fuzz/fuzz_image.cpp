// Image decoding through core's reader (OpenImageIO): the first byte picks the format by the
// extension the file gets, the rest is the file. Odd shapes, 0x0, 1xN and huge declared sizes
// must come back as an image or as InputError.
#include <OpenImageIO/imageio.h>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>

#include "fuzz_input.h"

// OpenImageIO's and OpenEXR's worker threads, started for every file, cost far more than the
// decoding of a small input; one thread decodes the same way.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  OIIO::attribute("threads", 1);
  OIIO::attribute("exr_threads", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  if (size < 1) return 0;
  static const char* const kNames[] = {"image.png", "image.tif", "image.jpg", "image.exr", "image.bmp", "image.pnm"};
  const std::string name = kNames[data[0] % std::size(kNames)];
  const auto path = fuzz::input_file(data + 1, size - 1, name);
  fuzz::expect_clean([&] {
    // Declared sizes from 4 to 100 megapixels would be read as they are, up to 1.6 GB for a
    // file of a few bytes: legitimate, and too slow to fuzz. The harness refuses them from the
    // header, as a caller that knows its frame size does; below and above, every input is read.
    const cv::Mat image = read_image(path, [](const ImageHeader& header) {
      const double pixels = static_cast<double>(header.size.width) * header.size.height;
      if (pixels > 4e6) throw InputError("4-100 megapixels");
    });
    if (image.empty() || image.total() > kMaxImagePixels) __builtin_trap();
  });
  return 0;
}
