#pragma once
// `celkit segment train`: labelled reference frames in, a segmentation model file out
// (de Juan & Bodenheimer Sec. 3; segment/train_model.h does the work).
#include <filesystem>
#include <vector>

#include <celkit/segment/segmenter.h>
#include <celkit/segment/train_model.h>

namespace celkit::pipeline {

struct TrainJobOptions {
  std::vector<segment::TrainingFrame> frames;
  segment::TrainOptions train;
  std::filesystem::path output;  // the model JSON, written atomically
};

struct TrainJobSummary {
  segment::SegmentationModel model;
  double seconds = 0;  // the training, grid search included
  segment::Method auto_method = segment::Method::Exposure;  // what `library build --method auto` runs
};

// Throws InputError as segment::train_model does.
TrainJobSummary run_train_job(const TrainJobOptions& options);

}  // namespace celkit::pipeline
