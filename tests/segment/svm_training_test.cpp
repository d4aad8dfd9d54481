#include <celkit/core/error.h>
#include <celkit/segment/segmentation_model.h>
#include <celkit/segment/svm_classifier.h>
#include <celkit/segment/svm_training.h>

#include <random>

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace celkit::segment {
namespace {

// Two colour clusters: character around dark red, background around light grey.
TrainingSamples two_clusters(int per_class, double spread, unsigned seed = 7) {
  TrainingSamples s;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, spread);
  for (int i = 0; i < 2 * per_class; ++i) {
    const bool character = i < per_class;
    const double centre[3] = {character ? 0.6 : 0.85, character ? 0.15 : 0.85, character ? 0.1 : 0.8};
    for (double c : centre) s.x.push_back(std::clamp(c + noise(rng), 0.0, 1.0));
    s.y.push_back(character ? +1 : -1);
  }
  return s;
}

TEST(SvmTraining, SeparableClustersAreLearnedPerfectly) {
  const TrainedSvm svm = train_svm(two_clusters(100, 0.03));
  EXPECT_DOUBLE_EQ(svm.cv_accuracy, 1.0);
  EXPECT_EQ(svm.folds, 5);
  EXPECT_EQ(svm.character_samples, 100);
  EXPECT_EQ(svm.background_samples, 100);
  const SvmClassifier classifier(svm.libsvm_model, 3);
  const double red[3] = {0.6, 0.15, 0.1}, grey[3] = {0.85, 0.85, 0.8};
  EXPECT_TRUE(classifier.is_character(red));
  EXPECT_FALSE(classifier.is_character(grey));
}

TEST(SvmTraining, ChosenParametersLieOnTheLog2Grid) {
  const TrainedSvm svm = train_svm(two_clusters(50, 0.1));
  const double log2c = std::log2(svm.c), log2g = std::log2(svm.gamma);
  EXPECT_EQ(log2c, std::round(log2c));
  EXPECT_GE(log2c, -5);
  EXPECT_LE(log2c, 15);
  EXPECT_EQ(static_cast<int>(log2c + 5) % 2, 0);
  EXPECT_GE(log2g, -15);
  EXPECT_LE(log2g, 3);
}

TEST(SvmTraining, CoarseToFineLandsOnTheGridAsAccurateAsTheFullSearch) {
  const TrainingSamples samples = two_clusters(100, 0.12);  // overlapping: accuracy varies over the grid
  GridSearchOptions coarse;
  coarse.coarse_to_fine = true;
  const TrainedSvm full = train_svm(samples), fast = train_svm(samples, coarse);
  const double log2c = std::log2(fast.c), log2g = std::log2(fast.gamma);
  EXPECT_EQ(static_cast<int>(log2c + 5) % 2, 0);
  EXPECT_EQ(static_cast<int>(3 - log2g) % 2, 0);
  EXPECT_LE(fast.cv_accuracy, full.cv_accuracy);  // the full search sees every point the fast one does
  EXPECT_GE(fast.cv_accuracy, full.cv_accuracy - 0.01);
}

TEST(SvmTraining, SubsamplingCapsEachClass) {
  GridSearchOptions options;
  options.max_samples_per_class = 40;
  const TrainedSvm svm = train_svm(two_clusters(100, 0.03), options);
  EXPECT_EQ(svm.character_samples, 40);
  EXPECT_EQ(svm.background_samples, 40);
}

TEST(SvmTraining, OneClassIsAnInputError) {
  TrainingSamples s = two_clusters(10, 0.03);
  std::fill(s.y.begin(), s.y.end(), +1);
  EXPECT_THROW(train_svm(s), InputError);
}

TEST(SvmClassifier, DecisionMatchesLibsvmBitForBit) {
  const TrainedSvm svm = train_svm(two_clusters(60, 0.3));  // overlapping: many support vectors
  const SvmClassifier classifier(svm.libsvm_model, 3);
  ASSERT_GT(classifier.support_vector_count(), 5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double x[3] = {unit(rng), unit(rng), unit(rng)};
    ASSERT_EQ(classifier.is_character(x), classifier.predict_libsvm(x));
  }
}

TEST(SegmentationModel, FileRoundTripKeepsEverything) {
  SegmentationModel model;
  model.features = FeatureSet::RgbFlow;
  model.flow_scale = 4;
  TrainingSamples s = two_clusters(20, 0.03);
  s.dimensions = 4;
  std::vector<double> x4;
  for (std::size_t i = 0; i < s.y.size(); ++i) {
    x4.insert(x4.end(), s.x.begin() + 3 * i, s.x.begin() + 3 * i + 3);
    x4.push_back(s.y[i] > 0 ? 0.5 : 0.0);
  }
  s.x = x4;
  model.svm = train_svm(s);
  model.training_frames = {"a.png"};
  model.ink_coverage = 0.4;
  const auto dir = test::scratch_dir("model");
  save_model(dir / "m.json", model);
  const SegmentationModel back = load_model(dir / "m.json");
  EXPECT_EQ(back.features, FeatureSet::RgbFlow);
  EXPECT_EQ(back.flow_scale, 4);
  EXPECT_EQ(back.svm.c, model.svm.c);
  EXPECT_EQ(back.svm.gamma, model.svm.gamma);
  EXPECT_EQ(back.svm.cv_accuracy, model.svm.cv_accuracy);
  EXPECT_EQ(back.svm.libsvm_model, model.svm.libsvm_model);
  EXPECT_EQ(back.training_frames, model.training_frames);
  EXPECT_EQ(back.ink_coverage, 0.4);
  EXPECT_FALSE(back.exposure);  // none recorded: none read
}

}  // namespace
}  // namespace celkit::segment
