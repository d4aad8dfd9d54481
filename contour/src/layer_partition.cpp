#include <celkit/contour/layer_partition.h>

#include <algorithm>
#include <charconv>
#include <set>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>

namespace celkit::contour {
namespace {

[[noreturn]] void bad(const std::filesystem::path& file, const std::string& why) {
  throw InputError(file.string() + ": " + why);
}

}  // namespace

LayerPartition read_layer_partition(const std::filesystem::path& labels, const std::filesystem::path& names) {
  const cv::Mat image = read_image(labels, [&](const ImageHeader& header) {
    if (header.channels != 1 || (header.depth != CV_8U && header.depth != CV_16U))
      bad(labels, "not a layer label image (needs one channel of 8 or 16 bits)");
  });
  LayerPartition partition;
  partition.depth = image.depth();
  image.convertTo(partition.labels, CV_16U);

  std::set<int> present;
  for (int y = 0; y < image.rows; ++y) {
    const auto* row = partition.labels.ptr<std::uint16_t>(y);
    for (int x = 0; x < image.cols; ++x)
      if (row[x] != 0) present.insert(row[x]);
  }
  std::vector<LayerInfo> layers;
  std::vector<int> order;
  if (!names.empty()) {
    const nlohmann::json doc = read_json(names);
    if (!doc.is_object()) bad(names, "expected an object of layer names");
    for (const auto& [key, value] : doc.items()) {
      if (key == "paint_order") {
        if (!value.is_array()) bad(names, "paint_order must be a list of layer ids");
        for (const auto& id : value) {
          if (!id.is_number_integer()) bad(names, "paint_order must be a list of layer ids");
          order.push_back(id.get<int>());
        }
        continue;
      }
      int id = -1;
      const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), id);
      if (ec != std::errc() || end != key.data() + key.size() || id < 0 || !value.is_string()) {
        bad(names, "'" + key + "' is not a layer id with a name");
      }
      if (id != 0) layers.push_back({id, value.get<std::string>()});
    }
  }
  for (int id : present) {
    if (std::none_of(layers.begin(), layers.end(), [&](const LayerInfo& l) { return l.id == id; })) {
      if (!names.empty()) bad(names, "names no layer " + std::to_string(id) + ", which " + labels.string() + " uses");
      layers.push_back({id, "layer " + std::to_string(id)});
    }
  }
  if (order.empty()) {  // lower ids in front: paint the highest first
    std::sort(layers.begin(), layers.end(), [](const LayerInfo& a, const LayerInfo& b) { return a.id > b.id; });
  } else {
    if (order.size() != layers.size()) bad(names, "paint_order must list every layer once");
    std::vector<LayerInfo> sorted;
    for (int id : order) {
      const auto it = std::find_if(layers.begin(), layers.end(), [&](const LayerInfo& l) { return l.id == id; });
      if (it == layers.end()) bad(names, "paint_order names an unknown layer " + std::to_string(id));
      sorted.push_back(*it);
    }
    layers = std::move(sorted);
  }
  partition.layers = std::move(layers);
  return partition;
}

cv::Mat layer_mask(const LayerPartition& partition, int id) {
  cv::Mat mask = partition.labels == id;
  return mask;
}

cv::Mat compose_layers(const std::vector<std::pair<int, cv::Mat>>& back_to_front, cv::Size size, int depth) {
  cv::Mat labels(size, CV_16U, cv::Scalar(0));
  for (const auto& [id, mask] : back_to_front) labels.setTo(id, mask);
  cv::Mat out;
  labels.convertTo(out, depth);
  return out;
}

}  // namespace celkit::contour
