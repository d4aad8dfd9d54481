#pragma once
// The segmentation model file (README, "Formats"): one JSON document with the feature set and
// its scaling, the chosen C and gamma, the cross-validation accuracy, the sample counts and the
// libsvm model text.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <celkit/segment/exposure.h>
#include <celkit/segment/features.h>
#include <celkit/segment/svm_training.h>

namespace celkit::segment {

struct SegmentationModel {
  FeatureSet features = FeatureSet::Rgb;
  double flow_scale = 8.0;   // flow feature = flow magnitude (px/frame) / flow_scale
  TrainedSvm svm;
  int labelled_character = 0;   // labelled pixels before any subsampling
  int labelled_background = 0;
  std::vector<std::string> training_frames;  // as given on the command line
  // The training frames' mean channel statistics, for exposure matching (exposure.h); models
  // written before it was recorded have none.
  std::optional<ChannelStats> exposure;
  // How much of its silhouette the character class covers on the training frames
  // (line_art_fill.h, ink_coverage): low for line drawings, near 1 for cels. None in models
  // written before it was recorded.
  std::optional<double> ink_coverage;
};

// Writes the model atomically.
void save_model(const std::filesystem::path& path, const SegmentationModel& model);
// Reads a model. Throws InputError naming the file if it is not a celkit segmentation model.
SegmentationModel load_model(const std::filesystem::path& path);

}  // namespace celkit::segment
