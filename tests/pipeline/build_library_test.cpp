#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/pipeline/build_library.h>
#include <celkit/pipeline/library_manifest.h>
#include <celkit/segment/features.h>
#include <celkit/segment/segmenter.h>
#include <celkit/segment/train_model.h>

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "support/test_support.h"

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

class LibraryBuildTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("lib");
    const auto kid = test::data_dir() / "kid" / "scanned";
    segment::TrainOptions train;
    train.grid.max_samples_per_class = 150;
    segment::save_model(dir_ / "model.json",
                        segment::train_model({{kid / "frames" / "frame_0000.jpg", kid / "scribbles" / "frame_0000.png"}}, train));
    fs::create_directories(dir_ / "in");
    for (const char* n : {"0000", "0001", "0002", "0003"})
      fs::copy(kid / "frames" / ("frame_" + std::string(n) + ".jpg"), dir_ / "in");
    options_.model = dir_ / "model.json";
    options_.output = dir_ / "out";
    options_.jobs = 2;
  }
  void use_all_inputs() {
    options_.frames.clear();
    for (const auto& e : fs::directory_iterator(dir_ / "in")) options_.frames.push_back(e.path());
    std::sort(options_.frames.begin(), options_.frames.end());
  }
  fs::path dir_;
  LibraryBuildOptions options_;
};

TEST_F(LibraryBuildTest, WritesMasksCutoutsManifestAndSheet) {
  use_all_inputs();
  const LibraryBuildSummary s = build_library(options_);
  EXPECT_EQ(s.frames, 4u);
  EXPECT_EQ(s.built, 4u);
  EXPECT_EQ(s.failed, 0u);
  const auto manifest = read_manifest(options_.output);
  ASSERT_TRUE(manifest);
  ASSERT_EQ(manifest->frames.size(), 4u);
  const FrameRecord& r = manifest->frames[0];
  const cv::Mat mask = read_image(options_.output / r.mask);
  const cv::Mat cutout = read_image(options_.output / r.cutout);
  ASSERT_EQ(cutout.type(), CV_8UC4);
  cv::Mat alpha;
  cv::extractChannel(cutout, alpha, 3);
  EXPECT_EQ(cv::norm(alpha, mask, cv::NORM_INF), 0.0);  // alpha is the mask
  EXPECT_EQ(r.area, cv::countNonZero(mask));
  EXPECT_GT(r.area, 0.2 * mask.total());
  EXPECT_TRUE(fs::exists(options_.output / "contact_sheet.png"));
  const nlohmann::json doc = read_json(options_.output / "manifest.json");
  EXPECT_EQ(doc["outputs"].size(), 4u * 2 + 1);
}

TEST_F(LibraryBuildTest, RerunSkipsDoneFramesAndForceRedoesThem) {
  use_all_inputs();
  build_library(options_);
  const LibraryBuildSummary again = build_library(options_);
  EXPECT_EQ(again.skipped, 4u);
  EXPECT_EQ(again.built, 0u);
  options_.force = true;
  EXPECT_EQ(build_library(options_).built, 4u);
}

TEST_F(LibraryBuildTest, OtherSettingsOnAnExistingLibraryNeedForce) {
  use_all_inputs();
  build_library(options_);
  options_.morphology.largest_only = true;
  EXPECT_THROW(build_library(options_), InputError);
}

TEST_F(LibraryBuildTest, SixteenBitFramesGiveSixteenBitCutouts) {
  cv::Mat frame = read_image(dir_ / "in" / "frame_0000.jpg"), deep;
  frame.convertTo(deep, CV_16U, 257.0);
  write_image(dir_ / "deep.png", deep);
  options_.frames = {dir_ / "deep.png"};
  build_library(options_);
  EXPECT_EQ(read_image(options_.output / "cutouts" / "deep.png").type(), CV_16UC4);
}

TEST_F(LibraryBuildTest, BadFramesAreFlaggedAndTheRestIsBuilt) {
  std::ofstream(dir_ / "in" / "frame_0004.png") << "not an image";
  write_image(dir_ / "in" / "frame_0005.png", cv::Mat(1008, 576, CV_8UC3, cv::Scalar(255, 255, 255)));  // blank paper
  cv::Mat small;
  cv::resize(read_image(dir_ / "in" / "frame_0003.jpg"), small, cv::Size(288, 504));
  write_image(dir_ / "in" / "frame_0006.png", small);
  use_all_inputs();
  const LibraryBuildSummary s = build_library(options_);
  EXPECT_EQ(s.failed, 1u);
  const auto manifest = read_manifest(options_.output);
  ASSERT_TRUE(manifest);
  auto flags_of = [&](const std::string& stem) {
    for (const FrameRecord& r : manifest->frames)
      if (fs::path(r.input).stem() == stem) return r.flags;
    return std::vector<std::string>{"missing"};
  };
  auto has = [](const std::vector<std::string>& flags, const char* f) {
    return std::find(flags.begin(), flags.end(), f) != flags.end();
  };
  EXPECT_TRUE(has(flags_of("frame_0004"), kFlagFailed));
  EXPECT_TRUE(has(flags_of("frame_0005"), kFlagEmpty));
  EXPECT_TRUE(has(flags_of("frame_0005"), kFlagAreaJump));
  EXPECT_TRUE(has(flags_of("frame_0006"), kFlagSizeDiffers));
  EXPECT_TRUE(flags_of("frame_0001").empty());
}

// Flow models see each frame's neighbours: the build decodes every frame once and hands it on
// as a neighbour, and its masks are those of segmenting each frame with the flow from the frames
// before and after it (none before the first, none after the last).
TEST_F(LibraryBuildTest, FlowModelsGetEachFramesTrueNeighbours) {
  const auto kid = test::data_dir() / "kid" / "scanned";
  segment::TrainOptions train;
  train.features = segment::FeatureSet::RgbFlow;
  train.grid.max_samples_per_class = 100;
  segment::save_model(dir_ / "flow.json", segment::train_model({{kid / "frames" / "frame_0001.jpg",
                                                                  kid / "scribbles" / "frame_0000.png"}}, train));
  use_all_inputs();
  options_.model = dir_ / "flow.json";
  ASSERT_EQ(build_library(options_).failed, 0u);
  const segment::Segmenter segmenter(segment::load_model(dir_ / "flow.json"), options_.classification, options_.method);
  std::vector<cv::Mat> frames;
  for (const fs::path& f : options_.frames) frames.push_back(read_image(f));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const cv::Mat flow = segment::flow_magnitude(i > 0 ? &frames[i - 1] : nullptr, frames[i],
                                                 i + 1 < frames.size() ? &frames[i + 1] : nullptr);
    const cv::Mat expected = segmenter.segment(frames[i], flow, options_.morphology);
    const cv::Mat built = read_image(options_.output / "masks" / (options_.frames[i].stem().string() + ".png"));
    EXPECT_EQ(cv::norm(built, expected, cv::NORM_INF), 0.0) << options_.frames[i];
  }
}

}  // namespace
}  // namespace celkit::pipeline
