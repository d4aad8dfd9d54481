#pragma once
// The whole character between two keys (de Juan & Bodenheimer Sec. 4.1): each layer inbetweened
// on its own, then the layers reassembled in their paint order into one label image.
#include <map>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <celkit/contour/layer_inbetween.h>
#include <celkit/contour/layer_partition.h>
#include <celkit/core/progress.h>

namespace celkit::contour {

struct CharacterFrame {
  double t = 0;
  cv::Mat labels;  // value = layer id, the partitions' depth
  std::vector<std::pair<int, LayerSlice>> layers;  // back to front
};

class CharacterInbetween {
 public:
  // Fits every layer of the partitions (in parallel). A layer present in one key only is an
  // InputError naming it; layers empty in both keys are skipped. `edits` maps layer ids to
  // that layer's guidance.
  CharacterInbetween(const LayerPartition& a, const LayerPartition& b, const ContourOptions& options = {},
                     const std::map<int, LayerEdits>& edits = {}, const Progress& progress = {});

  CharacterFrame at(double t) const;
  const std::vector<LayerInfo>& layers() const { return layers_; }  // back to front, fitted ones
  const LayerInbetween& layer(std::size_t i) const { return *fits_[i]; }

 private:
  cv::Size size_;
  int depth_ = CV_8U;
  std::vector<LayerInfo> layers_;
  std::vector<std::unique_ptr<LayerInbetween>> fits_;
};

}  // namespace celkit::contour
