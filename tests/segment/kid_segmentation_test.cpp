// The kid's scanned sequence (data/kid/scanned): train on the scribbles of frames 0, 30 and 60,
// segment all 61 frames, score against the true masks. Measured: mean IoU 0.9811, min 0.9748
// (frame 17) for rgb; the losses are the blurred one-pixel outline ring and the gap between arm
// and body, which hole filling closes as the paper's automatic flood fill does.
#include <celkit/core/frame_sequence.h>
#include <celkit/core/image_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/segment/morphology.h>
#include <celkit/segment/segmenter.h>
#include <celkit/segment/train_model.h>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace celkit::segment {
namespace {

struct SequenceScore {
  double mean = 0, min = 1;
};

SequenceScore segment_kid(FeatureSet features, int step) {
  const auto kid = test::data_dir() / "kid" / "scanned";
  std::vector<TrainingFrame> training;
  for (const char* n : {"0000", "0030", "0060"})
    training.push_back({kid / "frames" / ("frame_" + std::string(n) + ".jpg"),
                        kid / "scribbles" / ("frame_" + std::string(n) + ".png")});
  TrainOptions options;
  options.features = features;
  const Segmenter segmenter(train_model(training, options));
  const auto frames = list_frames(kid / "frames");
  SequenceScore score;
  int count = 0;
  double sum = 0;
  for (std::size_t i = 0; i < frames.size(); i += step) {
    const cv::Mat frame = read_image(frames[i]);
    cv::Mat flow;
    if (segmenter.needs_flow()) {
      const cv::Mat previous = read_image(frames[i > 0 ? i - 1 : i + 1]);
      const cv::Mat next = read_image(frames[i + 1 < frames.size() ? i + 1 : i - 1]);
      flow = flow_magnitude(&previous, frame, &next);
    }
    const cv::Mat mask = clean_mask(segmenter.classify(frame, flow));
    const cv::Mat truth = mask_from_image(read_image(kid / "truth" / (frames[i].stem().string() + ".png")));
    const double v = iou(mask, truth);
    sum += v;
    score.min = std::min(score.min, v);
    ++count;
  }
  score.mean = sum / count;
  return score;
}

TEST(KidSegmentation, RgbModelReachesMeasuredIouOnAll61Frames) {
  const SequenceScore s = segment_kid(FeatureSet::Rgb, 1);
  EXPECT_GE(s.mean, 0.975);  // measured 0.9811
  EXPECT_GE(s.min, 0.970);   // measured 0.9748
}

TEST(KidSegmentation, RgbFlowModelReachesMeasuredIou) {
  // Every 5th frame (flow costs more). The background is static, so flow adds little here.
  const SequenceScore s = segment_kid(FeatureSet::RgbFlow, 5);
  EXPECT_GE(s.mean, 0.975);  // measured on all 61 frames: mean 0.9802, min 0.9731
  EXPECT_GE(s.min, 0.965);
}

}  // namespace
}  // namespace celkit::segment
