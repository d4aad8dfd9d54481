// Image decoding through core's reader (OpenImageIO): the first byte picks the format by the
// extension the file gets, the rest is the file. Odd shapes, 0x0, 1xN and huge declared sizes
// must come back as an image or as InputError.
#include <OpenImageIO/imageio.h>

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
  // Declared sizes from 4 to 100 megapixels are read as they are, which allocates up to 1.6 GB
  // for a file of a few bytes: legitimate, and too slow to fuzz. Below and above (refused before
  // any allocation) every input is read. EXR files skip the probe: opening them raw is what
  // celkit's reader guards against (a header that declares a huge attribute).
  if (auto probe = name == "image.exr" ? nullptr : OIIO::ImageInput::open(path.string())) {
    const double pixels = static_cast<double>(probe->spec().width) * probe->spec().height;
    if (pixels > 4e6 && pixels <= kMaxImagePixels) return 0;
  }
  OIIO::geterror();  // the probe's message, if it failed, is not the reader's
  fuzz::expect_clean([&] {
    const cv::Mat image = read_image(path);
    if (image.empty() || image.total() > kMaxImagePixels) __builtin_trap();
  });
  return 0;
}
