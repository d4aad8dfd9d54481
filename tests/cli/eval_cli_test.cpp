// `celkit eval inbetween` and `celkit eval tween` end to end on the kid: one JSON object with
// celkit and every baseline of the same run, the text table, and bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/core/image_io.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::run_celkit;

std::string kid(const std::string& rest) { return (test::data_dir() / "kid" / rest).string(); }

std::string eval_inbetween_args(const std::string& truth) {
  return "eval inbetween " + kid("rgba/frame_0000.png") + " " + kid("rgba/frame_0060.png") + " --layers-a " +
         kid("layers/frame_0000.png") + " --layers-b " + kid("layers/frame_0060.png") + " --layer-names " +
         kid("layers/layers.json") + " --truth " + truth;
}

std::string eval_tween_args(const std::string& truth) {
  return "eval tween " + kid("lineart/frame_0000.png") + " " + kid("lineart/frame_0060.png") + " --truth " + truth;
}

TEST(EvalCli, InbetweenScoresCelkitAndTheFourBaselinesInOneRun) {
  const auto r = run_celkit(eval_inbetween_args(kid("rgba/frame_0030.png")) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output);
  EXPECT_EQ(doc["t"].get<double>(), 0.5);
  ASSERT_EQ(doc["methods"].size(), 5u);
  const std::vector<std::string> methods{"celkit", "nearest key", "cross-dissolve", "SDF blend + dissolve",
                                         "DIS flow midpoint"};
  for (std::size_t i = 0; i < methods.size(); ++i) EXPECT_EQ(doc["methods"][i]["method"], methods[i]);
  // The figures of tests/pipeline/kid_inbetween_test.cpp: measured IoU 0.9934, 21.36 dB.
  const auto& celkit = doc["methods"][0];
  EXPECT_GT(celkit["iou"].get<double>(), 0.993);
  EXPECT_GT(celkit["psnr_db"].get<double>(), 21.0);
  EXPECT_GT(celkit["psnr_db"].get<double>(), doc["methods"][1]["psnr_db"].get<double>());  // nearest key, 16.3 dB

  const auto text = run_celkit(eval_inbetween_args(kid("rgba/frame_0030.png")));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  for (const auto& m : methods) EXPECT_NE(text.output.find(m), std::string::npos) << m;
}

TEST(EvalCli, InbetweenRefusesATruthOfAnotherSize) {
  const auto dir = test::scratch_dir("eval_inbetween");
  write_image(dir / "small.png", cv::Mat(40, 30, CV_8UC4, cv::Scalar::all(255)));
  const auto r = run_celkit(eval_inbetween_args((dir / "small.png").string()));
  test::expect_input_error(r, "small.png", dir / "nothing-written");
}

TEST(EvalCli, TweenScoresCelkitAndTheThreeBaselinesInOneRun) {
  const auto r = run_celkit(eval_tween_args(kid("lineart/frame_0030.png")) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output);
  ASSERT_EQ(doc["methods"].size(), 4u);
  EXPECT_EQ(doc["methods"][0]["method"], "celkit (spirals)");
  EXPECT_EQ(doc["methods"][1]["method"], "linear trajectories");
  EXPECT_EQ(doc["methods"][2]["method"], "cross-dissolve");
  EXPECT_EQ(doc["methods"][3]["method"], "nearest key");
  // The figures of tests/pipeline/tween_quality_test.cpp: measured 1.990, cross-dissolve 2.96.
  const double celkit = doc["methods"][0]["chamfer_x1e5"].get<double>();
  EXPECT_LT(celkit, 2.03);
  EXPECT_LT(celkit, doc["methods"][2]["chamfer_x1e5"].get<double>());
  EXPECT_GT(doc["matched"].get<int>(), 300);  // measured 317 of 331
  EXPECT_EQ(doc["strokes_a"].get<int>(), 331);

  const auto text = run_celkit(eval_tween_args(kid("lineart/frame_0030.png")));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("celkit (spirals)"), std::string::npos) << text.output;
}

TEST(EvalCli, TweenRefusesATruthOfAnotherSizeAndAMissingFile) {
  const auto dir = test::scratch_dir("eval_tween");
  write_image(dir / "small.png", cv::Mat(40, 30, CV_8UC3, cv::Scalar::all(255)));
  test::expect_input_error(run_celkit(eval_tween_args((dir / "small.png").string())), "small.png",
                           dir / "nothing-written");
  EXPECT_EQ(run_celkit(eval_tween_args((dir / "missing.png").string())).exit_code, 2);
}

}  // namespace
}  // namespace celkit
