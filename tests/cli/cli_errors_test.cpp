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

std::string scanned(const std::string& rest) { return test::kid("scanned/" + rest); }


// `celkit segment train` on kid frame 0 with `scribble` saved as dir/file, the model to dir/m.json.
test::CommandResult train_with_scribble(const fs::path& dir, const cv::Mat& scribble, const std::string& file) {
  write_image(dir / file, scribble);
  return run_celkit("segment train --frame " + scanned("frames/frame_0000.jpg") + " --labels " + (dir / file).string() +
                    " -o " + (dir / "m.json").string());
}

// A model trained on one kid frame's scribbles (50 samples a class), at `model`.
void train_model(const std::string& frame, const std::string& extra, const fs::path& model) {
  ASSERT_EQ(run_celkit("segment train --frame " + scanned("frames/" + frame + ".jpg") + " --labels " +
                       scanned("scribbles/" + frame + ".png") + " --max-samples 50 " + extra + " -o " + model.string())
                .exit_code,
            0);
}

test::CommandResult build_library(const fs::path& model, const fs::path& out, const std::string& frames) {
  return run_celkit("library build --model " + model.string() + " -o " + out.string() + " " + frames);
}

TEST(CliErrors, MissingModelNamesTheFileAndWritesNothing) {
  const auto dir = test::scratch_dir("nomodel");
  test::expect_input_error(build_library(dir / "absent.json", dir / "out", scanned("frames/frame_0000.jpg")), "absent.json",
                           dir / "out");
}

TEST(CliErrors, LabelsWithOneClassAreRefused) {
  const auto dir = test::scratch_dir("oneclass");
  cv::Mat scribble(1008, 576, CV_8UC3, cv::Scalar(0, 0, 0));
  scribble(cv::Rect(250, 500, 4, 4)).setTo(cv::Scalar(255, 0, 0));  // character only
  test::expect_input_error(train_with_scribble(dir, scribble, "s.png"), "s.png: the labels need", dir / "m.json");
}

TEST(CliErrors, ScribbleOfAnotherSizeNamesTheFile) {
  const auto dir = test::scratch_dir("size");
  test::expect_input_error(train_with_scribble(dir, cv::Mat(100, 100, CV_8UC3, cv::Scalar(0, 0, 255)), "small.png"),
                           "small.png", dir / "m.json");
}

TEST(CliErrors, ModelForAnotherFeatureSetIsRefused) {
  const auto dir = test::scratch_dir("features");
  train_model("frame_0030", "--features rgb+flow", dir / "flow.json");
  // Claim RGB features for the four-feature model.
  std::ifstream in(dir / "flow.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("\"rgb+flow\""), 10, "\"rgb\"");
  std::ofstream(dir / "lying.json") << text;
  test::expect_input_error(build_library(dir / "lying.json", dir / "out", scanned("frames/frame_0000.jpg")), "feature set",
                           dir / "out");
}

TEST(CliErrors, UnreadableFrameFailsTheRunButKeepsTheOthers) {
  const auto dir = test::scratch_dir("unreadable");
  train_model("frame_0000", "", dir / "m.json");
  std::ofstream(dir / "broken.png") << "garbage";
  const auto r = build_library(dir / "m.json", dir / "out", (dir / "broken.png").string() + " " + scanned("frames/frame_0001.jpg"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("1 of 2 frames failed"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out" / "masks" / "frame_0001.png"));
  EXPECT_FALSE(fs::exists(dir / "out" / "masks" / "broken.png"));
}

TEST(CliErrors, JsonNumbersBeyondADoubleAreBadJsonNamingTheFile) {
  // Found by the stroke-graph fuzz target: the number escaped the JSON reader as an internal
  // error (exit 1).
  const auto dir = test::scratch_dir("json_overflow");
  std::ofstream(dir / "key.json") << R"({"width": 2e0772})";
  test::expect_input_errors({{"tween " + (dir / "key.json").string() + " " + (dir / "key.json").string() + " -o " +
                                  (dir / "out").string(),
                              "key.json: not valid JSON (number overflow"}},
                            dir / "out");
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

TEST(CliErrors, AbsurdNumericOptionsAreRefusedBeforeAnyWork) {
  // Each was accepted as a positive number and ended in std::bad_alloc or a NumericError (exit 1):
  // a vertex every micron of every stroke, a surface a billion pixels deep, an elastic
  // registration that diverged.
  const std::string kid = (test::data_dir() / "kid").string();
  const std::string keys = kid + "/rgba/frame_0000.png " + kid + "/rgba/frame_0060.png --layers-a " + kid +
                           "/layers/frame_0000.png --layers-b " + kid + "/layers/frame_0060.png";
  const auto out = test::scratch_dir("absurd") / "out";
  const std::string lines = kid + "/lineart/frame_0000.png " + kid + "/lineart/frame_0060.png";
  test::expect_input_errors({{"tween " + lines + " --vertex-spacing 1e-6 -o " + out.string(), "--vertex-spacing"},
                             {"contour " + keys + " --key-spacing 1e9 -o " + out.string(), "--key-spacing"},
                             {"inbetween " + keys + " --mu 1e300 -o " + out.string(), "--mu"},
                             {"library build --model m.json -j 100000 -o " + out.string() + " " + kid, "--jobs"}},
                            out);
}

}  // namespace
}  // namespace celkit
