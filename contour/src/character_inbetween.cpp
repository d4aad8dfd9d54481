#include <celkit/contour/character_inbetween.h>

#include <algorithm>
#include <atomic>

#include <opencv2/core.hpp>
#include <tbb/parallel_for.h>

#include <celkit/core/error.h>

namespace celkit::contour {

CharacterInbetween::CharacterInbetween(const LayerPartition& a, const LayerPartition& b, const ContourOptions& options,
                                       const std::map<int, LayerEdits>& edits, const Progress& progress)
    : size_(a.labels.size()), depth_(a.depth) {
  if (a.labels.size() != b.labels.size()) {
    throw InputError("contour: the keys' layer images differ in size (" + std::to_string(a.labels.cols) + "x" +
                     std::to_string(a.labels.rows) + " and " + std::to_string(b.labels.cols) + "x" +
                     std::to_string(b.labels.rows) + ")");
  }
  std::vector<std::pair<cv::Mat, cv::Mat>> masks;
  for (const auto& info : a.layers) {
    const cv::Mat ma = layer_mask(a, info.id), mb = layer_mask(b, info.id);
    const int na = cv::countNonZero(ma), nb = cv::countNonZero(mb);
    if (na < kMinComponentArea && nb < kMinComponentArea) continue;
    if (na < kMinComponentArea || nb < kMinComponentArea) {
      throw InputError("contour: layer " + std::to_string(info.id) + " (" + info.name + ") is in key " +
                       (na ? "A" : "B") + " but not in key " + (na ? "B" : "A") +
                       "; give it in both keys or leave it out of both");
    }
    layers_.push_back(info);
    masks.emplace_back(ma, mb);
  }
  for (const auto& info : b.layers) {
    const bool known = std::any_of(a.layers.begin(), a.layers.end(), [&](const LayerInfo& l) { return l.id == info.id; });
    if (!known && cv::countNonZero(layer_mask(b, info.id)) >= kMinComponentArea) {
      throw InputError("contour: layer " + std::to_string(info.id) + " (" + info.name +
                       ") is in key B but not in key A; give it in both keys or leave it out of both");
    }
  }
  if (layers_.empty()) {
    throw InputError("contour: no layer covers " + std::to_string(kMinComponentArea) +
                     " pixels or more in the keys; there is nothing to inbetween");
  }
  fits_.resize(layers_.size());
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(std::size_t{0}, layers_.size(), [&](std::size_t i) {
    const auto it = edits.find(layers_[i].id);
    fits_[i] = std::make_unique<LayerInbetween>(masks[i].first, masks[i].second, options,
                                                it == edits.end() ? LayerEdits{} : it->second);
    progress(++done, layers_.size());
  });
}

CharacterFrame CharacterInbetween::at(double t) const {
  CharacterFrame frame;
  frame.t = t;
  std::vector<std::pair<int, cv::Mat>> masks;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    LayerSlice slice = fits_[i]->at(t);
    masks.emplace_back(layers_[i].id, slice.mask);
    frame.layers.emplace_back(layers_[i].id, std::move(slice));
  }
  frame.labels = compose_layers(masks, size_, depth_);
  return frame;
}

}  // namespace celkit::contour
