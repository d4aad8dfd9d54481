// The kid's scanned sequence (data/kid/scanned): train on the scribbles of frames 0, 30 and 60,
// segment all 61 frames, score against the true masks. Measured: mean IoU 0.9811, min 0.9748
// (frame 17) for rgb; the losses are the blurred one-pixel outline ring and the gap between arm
// and body, which hole filling closes as the paper's automatic flood fill does. The same over a
// wood panel (data/kid/scanned_wood), with the paper's method and with exposure matching.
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

struct KidScores {
  std::vector<SequenceScore> by_method;  // in the order asked for
  Method auto_method = Method::Auto;     // what Auto resolves to with the trained model
};

// Trains on the scribbles of frames 0, 30 and 60 of data/kid/<set>, segments every step-th frame
// with each method (one model, one run) and scores the masks against the true masks.
KidScores segment_kid(const std::string& set, FeatureSet features, int step,
                                       const std::vector<Method>& methods) {
  const auto kid = test::data_dir() / "kid" / set;
  std::vector<TrainingFrame> training;
  for (const char* n : {"0000", "0030", "0060"})
    training.push_back({kid / "frames" / ("frame_" + std::string(n) + ".jpg"),
                        kid / "scribbles" / ("frame_" + std::string(n) + ".png")});
  TrainOptions options;
  options.features = features;
  const SegmentationModel model = train_model(training, options);
  const auto frames = list_frames(kid / "frames");
  KidScores scores;
  scores.auto_method = auto_method(model);
  for (const Method method : methods) {
    const Segmenter segmenter(model, Classification::Tabulated, method);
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
      const cv::Mat mask = segmenter.segment(frame, flow, {});
      const cv::Mat truth = mask_from_image(read_image(kid / "truth" / (frames[i].stem().string() + ".png")));
      const double v = iou(mask, truth);
      sum += v;
      score.min = std::min(score.min, v);
      ++count;
    }
    score.mean = sum / count;
    scores.by_method.push_back(score);
  }
  return scores;
}

TEST(KidSegmentation, RgbModelReachesMeasuredIouOnAll61Frames) {
  const auto k = segment_kid("scanned", FeatureSet::Rgb, 1, {Method::Paper, Method::Exposure});
  const auto& s = k.by_method;
  EXPECT_GE(s[0].mean, 0.975);  // the paper's method: measured 0.9811
  EXPECT_GE(s[0].min, 0.970);   // measured 0.9748
  EXPECT_GE(s[1].mean, 0.978);  // with exposure matching: measured 0.9822
  EXPECT_GE(s[1].min, 0.978);   // measured 0.9816
  EXPECT_EQ(k.auto_method, Method::Exposure);  // the paint covers its silhouette (100 %)
}

TEST(KidSegmentation, RgbFlowModelReachesMeasuredIou) {
  // Every 5th frame (flow costs more). The background is static, so flow adds little here.
  const auto s = segment_kid("scanned", FeatureSet::RgbFlow, 5, {Method::Paper}).by_method;
  EXPECT_GE(s[0].mean, 0.975);  // measured on all 61 frames: mean 0.9802, min 0.9731
  EXPECT_GE(s[0].min, 0.965);
}

// Over the wood panel, which shares the character's browns, the film's exposure flicker pushes
// whole frames of wood across the colour SVM's boundary (the paper's method: frame 55 at 0.39);
// matched to the training frames' exposure first, every frame holds.
TEST(KidSegmentation, OverWoodExposureMatchingHoldsWhereThePapersMethodFails) {
  const auto k = segment_kid("scanned_wood", FeatureSet::Rgb, 1, {Method::Paper, Method::Exposure});
  const auto& s = k.by_method;
  EXPECT_LT(s[0].mean, 0.95);   // measured 0.9194
  EXPECT_LT(s[0].min, 0.5);     // measured 0.3909 (frame 55)
  EXPECT_GE(s[1].mean, 0.970);  // measured 0.9728
  EXPECT_GE(s[1].min, 0.965);   // measured 0.9699 (frame 22)
  EXPECT_EQ(k.auto_method, Method::Exposure);  // coverage 98 %
}

}  // namespace
}  // namespace celkit::segment
