// Bad input at the command line: one line naming the file and the fault, exit code 2, and
// nothing (half-)written.
#include <celkit/core/image_io.h>

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::run_celkit;

std::string kid(const std::string& rest) { return (test::data_dir() / "kid" / "scanned" / rest).string(); }

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// `celkit segment train` on kid frame 0 with `scribble` saved as dir/file, the model to dir/m.json.
test::CommandResult train_with_scribble(const fs::path& dir, const cv::Mat& scribble, const std::string& file) {
  write_image(dir / file, scribble);
  return run_celkit("segment train --frame " + kid("frames/frame_0000.jpg") + " --labels " + (dir / file).string() +
                    " -o " + (dir / "m.json").string());
}

TEST(CliErrors, MissingModelNamesTheFileAndWritesNothing) {
  const auto dir = test::scratch_dir("nomodel");
  const auto r = run_celkit("library build --model " + (dir / "absent.json").string() + " -o " +
                            (dir / "out").string() + " " + kid("frames/frame_0000.jpg"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("celkit: error: "), std::string::npos);
  EXPECT_NE(r.output.find("absent.json"), std::string::npos);
  EXPECT_EQ(count_lines(r.output), 1);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliErrors, LabelsWithOneClassAreRefused) {
  const auto dir = test::scratch_dir("oneclass");
  cv::Mat scribble(1008, 576, CV_8UC3, cv::Scalar(0, 0, 0));
  scribble(cv::Rect(250, 500, 4, 4)).setTo(cv::Scalar(255, 0, 0));  // character only
  const auto r = train_with_scribble(dir, scribble, "s.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("each class"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "m.json"));
}

TEST(CliErrors, ScribbleOfAnotherSizeNamesTheFile) {
  const auto dir = test::scratch_dir("size");
  const auto r = train_with_scribble(dir, cv::Mat(100, 100, CV_8UC3, cv::Scalar(0, 0, 255)), "small.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("small.png"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "m.json"));
}

TEST(CliErrors, ModelForAnotherFeatureSetIsRefused) {
  const auto dir = test::scratch_dir("features");
  ASSERT_EQ(run_celkit("segment train --frame " + kid("frames/frame_0030.jpg") + " --labels " +
                       kid("scribbles/frame_0030.png") + " --features rgb+flow --max-samples 50 -o " +
                       (dir / "flow.json").string())
                .exit_code,
            0);
  // Claim RGB features for the four-feature model.
  std::ifstream in(dir / "flow.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("\"rgb+flow\""), 10, "\"rgb\"");
  std::ofstream(dir / "lying.json") << text;
  const auto r = run_celkit("library build --model " + (dir / "lying.json").string() + " -o " +
                            (dir / "out").string() + " " + kid("frames/frame_0000.jpg"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("feature set"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliErrors, UnreadableFrameFailsTheRunButKeepsTheOthers) {
  const auto dir = test::scratch_dir("unreadable");
  ASSERT_EQ(run_celkit("segment train --frame " + kid("frames/frame_0000.jpg") + " --labels " +
                       kid("scribbles/frame_0000.png") + " --max-samples 50 -o " + (dir / "m.json").string())
                .exit_code,
            0);
  std::ofstream(dir / "broken.png") << "garbage";
  const auto r = run_celkit("library build --model " + (dir / "m.json").string() + " -o " + (dir / "out").string() +
                            " " + (dir / "broken.png").string() + " " + kid("frames/frame_0001.jpg"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("1 of 2 frames failed"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out" / "masks" / "frame_0001.png"));
  EXPECT_FALSE(fs::exists(dir / "out" / "masks" / "broken.png"));
}

TEST(CliErrors, UsageErrorsExitTwoAndHelpExitsZero) {
  EXPECT_EQ(run_celkit("library build").exit_code, 2);
  EXPECT_EQ(run_celkit("no-such-command").exit_code, 2);
  EXPECT_EQ(run_celkit("eval segment --masks /nonexistent --truth /nonexistent").exit_code, 2);
  for (const char* help : {"--help", "segment train --help", "library build --help", "eval segment --help", "demo --help"}) {
    const auto r = run_celkit(help);
    EXPECT_EQ(r.exit_code, 0) << help;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << help;
  }
  EXPECT_NE(run_celkit("--version").output.find("celkit "), std::string::npos);
}

}  // namespace
}  // namespace celkit
