// A layer partition (contour/layer_partition.h): the label image and its names JSON. The first
// byte picks which of the two is the input; the other is a small valid one.
#include <opencv2/core.hpp>

#include <celkit/contour/layer_partition.h>
#include <celkit/core/image_io.h>

#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace celkit;
  if (size < 1) return 0;
  static const std::filesystem::path labels = [] {
    cv::Mat m(8, 8, CV_8U, cv::Scalar(0));
    m(cv::Rect(0, 0, 4, 8)).setTo(1), m(cv::Rect(4, 0, 4, 4)).setTo(2);
    const auto path = fuzz::input_file("", "labels.png");
    write_image(path, m);
    return path;
  }();
  static const std::filesystem::path names = fuzz::input_file(R"({"1": "head", "2": "arm", "paint_order": [2, 1]})", "names.json");
  fuzz::expect_clean([&] {
    if (data[0] % 2) contour::read_layer_partition(labels, fuzz::input_file(data + 1, size - 1, "fuzzed_names.json"));
    else contour::read_layer_partition(fuzz::input_file(data + 1, size - 1, "fuzzed_labels.png"), names);
  });
  return 0;
}
