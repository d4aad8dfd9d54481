#pragma once
// A layer partition (README.md, "File formats"; de Juan & Bodenheimer Sec. 4.1): a label PNG in which
// value k marks layer k and 0 marks no layer, and an optional JSON naming the layers,
// {"1": "head", "2": "arm", ...}, with an optional "paint_order": [back, ..., front].
// Without a paint order, a lower id is nearer the viewer (layer 1 is painted last).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace celkit::contour {

struct LayerInfo {
  int id = 0;
  std::string name;
};

struct LayerPartition {
  cv::Mat labels;                 // CV_16U
  int depth = 0;                  // the file's depth (CV_8U or CV_16U), kept on output
  std::vector<LayerInfo> layers;  // back to front
};

// Reads the label image and, if `names` is not empty, the names and paint order. Throws
// InputError naming the file for a missing file, an image that is not one channel of 8 or 16
// bits, or a JSON that does not match the image.
LayerPartition read_layer_partition(const std::filesystem::path& labels, const std::filesystem::path& names = {});

// CV_8U 0/255: the pixels of layer `id`.
cv::Mat layer_mask(const LayerPartition& partition, int id);

// A label image of `depth` from layer masks given back to front: each painted over the earlier.
cv::Mat compose_layers(const std::vector<std::pair<int, cv::Mat>>& back_to_front, cv::Size size, int depth);

}  // namespace celkit::contour
