#include <celkit/pipeline/layer_keys.h>

#include <algorithm>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/contour/boundary_trace.h>
#include <celkit/core/error.h>
#include <celkit/core/image_io.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

std::string dimensions(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

void check_same_size(const cv::Mat& x, const fs::path& fx, const cv::Mat& y, const fs::path& fy, const char* what) {
  if (x.size() != y.size())
    throw InputError(fy.string() + ": " + dimensions(y) + ", but " + fx.string() + " is " + dimensions(x) + " (" + what + ")");
}

}  // namespace

nlohmann::json layer_job_record(const LayerJobOptions& o, const std::vector<double>& ts) {
  return {{"key_a", o.keys.key_a.string()}, {"key_b", o.keys.key_b.string()},
          {"layers_a", o.keys.layers_a.string()}, {"layers_b", o.keys.layers_b.string()},
          {"timing", o.timing}, {"t", ts}};
}

LayerKeys read_layer_keys(const LayerKeyFiles& f) {
  LayerKeys keys;
  keys.key_a = read_image(f.key_a), keys.key_b = read_image(f.key_b);
  const cv::Mat &a = keys.key_a, &b = keys.key_b;
  check_same_size(a, f.key_a, b, f.key_b, "the keys must have one size");
  if (a.channels() != b.channels() || a.depth() != b.depth()) {
    throw InputError(f.key_b.string() + ": " + std::to_string(b.channels()) + " channels at " +
                     std::to_string(8 * b.elemSize1()) + " bits, but " + f.key_a.string() + " has " +
                     std::to_string(a.channels()) + " at " + std::to_string(8 * a.elemSize1()) + " (the keys must match)");
  }
  keys.layers_a = contour::read_layer_partition(f.layers_a, f.layer_names);
  keys.layers_b = contour::read_layer_partition(f.layers_b, f.layer_names);
  check_same_size(a, f.key_a, keys.layers_a.labels, f.layers_a, "a key and its layer image must have one size");
  check_same_size(b, f.key_b, keys.layers_b.labels, f.layers_b, "a key and its layer image must have one size");
  for (const auto& [partition, file] : {std::pair{&keys.layers_a, &f.layers_a}, std::pair{&keys.layers_b, &f.layers_b}}) {
    const contour::LayerPartition& layers = *partition;  // clang 14 cannot capture a structured binding
    const bool any = std::any_of(layers.layers.begin(), layers.layers.end(), [&](const contour::LayerInfo& l) {
      return cv::countNonZero(contour::layer_mask(layers, l.id)) >= contour::kMinComponentArea;
    });
    if (!any) {
      throw InputError(file->string() + ": no layer covers " + std::to_string(contour::kMinComponentArea) +
                       " pixels or more; there is nothing to inbetween");
    }
  }
  if (!f.edits.empty()) keys.edits = contour::read_layer_edits(f.edits);
  return keys;
}

}  // namespace celkit::pipeline
