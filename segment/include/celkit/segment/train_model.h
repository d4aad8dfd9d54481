#pragma once
// Training a segmentation model from labelled reference frames (de Juan & Bodenheimer Sec. 3):
// collect the features of the labelled pixels, then grid search + final training (svm_training.h).
#include <filesystem>
#include <vector>

#include <celkit/core/progress.h>
#include <celkit/segment/segmentation_model.h>

namespace celkit::segment {

struct TrainingFrame {
  std::filesystem::path frame;   // may be empty if `labels` is JSON naming its frame
  std::filesystem::path labels;  // scribble image or JSON points (labels.h)
};

struct TrainOptions {
  FeatureSet features = FeatureSet::Rgb;
  double flow_scale = 8.0;  // px/frame that map to 1.0 in the flow feature
  GridSearchOptions grid;
};

// For RGB+flow, each frame's temporal neighbours are the frames before and after it in its
// folder (frame_sequence.h). Throws InputError naming the file at fault: unreadable frames or
// labels, frames of different sizes, no neighbour for the flow, a class without samples.
SegmentationModel train_model(const std::vector<TrainingFrame>& frames, const TrainOptions& options = {});

}  // namespace celkit::segment
