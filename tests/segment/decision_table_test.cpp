#include <celkit/core/image_io.h>
#include <celkit/segment/decision_table.h>
#include <celkit/segment/features.h>
#include <celkit/segment/svm_training.h>
#include <celkit/segment/train_model.h>

#include <cstdio>
#include <random>

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace celkit::segment {
namespace {

// Fraction of pixels where the table and libsvm's svm_predict give the same class.
double agreement(const DecisionTable& table, const SvmClassifier& classifier, const cv::Mat& rgb) {
  const cv::Mat mask = table.classify(rgb);
  long same = 0;
  for (int y = 0; y < rgb.rows; ++y)
    for (int x = 0; x < rgb.cols; ++x) {
      const auto f = rgb_feature(rgb, x, y);
      same += (mask.at<std::uint8_t>(y, x) != 0) == classifier.predict_libsvm(f.data());
    }
  return static_cast<double>(same) / rgb.total();
}

class KidModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto kid = test::data_dir() / "kid" / "scanned";
    TrainOptions options;
    options.grid.max_samples_per_class = 200;
    model_ = new SegmentationModel(train_model({{kid / "frames" / "frame_0000.jpg", kid / "scribbles" / "frame_0000.png"}}, options));
    frame_ = new cv::Mat(to_rgb(read_image(kid / "frames" / "frame_0045.jpg")));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete frame_;
  }
  static SegmentationModel* model_;
  static cv::Mat* frame_;
};
SegmentationModel* KidModel::model_ = nullptr;
cv::Mat* KidModel::frame_ = nullptr;

TEST_F(KidModel, TableAgreesWithLibsvmOnEveryPixelOfARealFrame) {
  const SvmClassifier classifier(model_->svm.libsvm_model, 3);
  const DecisionTable table(classifier);
  EXPECT_GT(table.stats().boundary_cells, 0);
  EXPECT_EQ(agreement(table, classifier, *frame_), 1.0);
}

TEST_F(KidModel, TableAgreesWithLibsvmOnSixteenBitAndFloatFrames) {
  const SvmClassifier classifier(model_->svm.libsvm_model, 3);
  const DecisionTable table(classifier);
  cv::Mat deep, unit;
  frame_->convertTo(deep, CV_16U, 257.0);
  deep += cv::Scalar(77, 13, 201);  // values between the 8-bit levels
  frame_->convertTo(unit, CV_32F, 1.0 / 255.0);
  EXPECT_EQ(agreement(table, classifier, deep), 1.0);
  EXPECT_EQ(agreement(table, classifier, unit), 1.0);
}

TEST(DecisionTable, AgreesWithLibsvmOnRandomColoursOfAHardModel) {
  // Overlapping classes give a model with many support vectors and a folded boundary.
  TrainingSamples s;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    const double r = unit(rng), g = unit(rng), b = unit(rng);
    s.x.insert(s.x.end(), {r, g, b});
    const bool character = std::sin(9 * r) + std::cos(7 * g) * b + 0.3 * (unit(rng) - 0.5) > 0.4;
    s.y.push_back(character ? +1 : -1);
  }
  const TrainedSvm svm = train_svm(s);
  const SvmClassifier classifier(svm.libsvm_model, 3);
  const DecisionTable table(classifier);
  ASSERT_GT(classifier.support_vector_count(), 20);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 200000; ++i) {
    const int r = byte(rng), g = byte(rng), b = byte(rng);
    const double x[3] = {r / 255.0, g / 255.0, b / 255.0};
    ASSERT_EQ(table.is_character(r, g, b), classifier.predict_libsvm(x)) << r << "," << g << "," << b;
  }
}

TEST(DecisionTable, ColoursOnTheBoundaryTakeLibsvmsOwnArithmetic) {
  // Two support vectors of opposite sign, red 100 and 156 apart: the decision value is zero, up
  // to rounding, on the plane red = 128. Its 65536 colours are where the factored sum and
  // libsvm's term-by-term sum could round to opposite signs, so the table must take libsvm's.
  char model[512];
  std::snprintf(model, sizeof model,
                "svm_type c_svc\nkernel_type rbf\ngamma 3\nnr_class 2\ntotal_sv 2\nrho 0\nlabel 1 -1\n"
                "nr_sv 1 1\nSV\n1 1:%.17g 2:0.5 3:0.5\n-1 1:%.17g 2:0.5 3:0.5\n",
                100 / 255.0, 156 / 255.0);
  const SvmClassifier classifier(model, 3);
  const DecisionTable table(classifier);
  EXPECT_GE(table.stats().exact_colours, 65536u);
  for (int r = 120; r <= 136; ++r)
    for (int g = 0; g < 256; g += 3)
      for (int b = 0; b < 256; ++b) {
        const double x[3] = {r / 255.0, g / 255.0, b / 255.0};
        ASSERT_EQ(table.is_character(r, g, b), classifier.predict_libsvm(x)) << r << "," << g << "," << b;
      }
}

}  // namespace
}  // namespace celkit::segment
