// `celkit eval inbetween` and `celkit eval tween` end to end on the kid: one JSON object with
// celkit and every baseline of the same run, the text table, and bad input. `celkit eval
// segment` on libraries: a library's flags scored against the truth, and the line-art method on
// a drawing.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/core/image_io.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::run_celkit;

using test::kid;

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

TEST(EvalCli, TweenScoresBothMatchersAndTheBaselinesInOneRun) {
  const auto r = run_celkit(eval_tween_args(kid("lineart/frame_0030.png")) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output);
  ASSERT_EQ(doc["methods"].size(), 6u);
  EXPECT_EQ(doc["methods"][0]["method"], "betweenit + spiral");
  EXPECT_EQ(doc["methods"][1]["method"], "betweenit + linear");
  EXPECT_EQ(doc["methods"][2]["method"], "kort + coons");
  EXPECT_EQ(doc["methods"][3]["method"], "kort + linear");
  EXPECT_EQ(doc["methods"][4]["method"], "cross-dissolve");
  EXPECT_EQ(doc["methods"][5]["method"], "nearest key");
  // The figures of tests/pipeline/tween_quality_test.cpp: measured 0.952, cross-dissolve 2.96,
  // the nearest key 1.789.
  const double celkit = doc["methods"][0]["chamfer_x1e5"].get<double>();
  EXPECT_LT(celkit, 1.00);
  EXPECT_LT(celkit, doc["methods"][4]["chamfer_x1e5"].get<double>());
  EXPECT_LT(celkit, doc["methods"][5]["chamfer_x1e5"].get<double>());
  EXPECT_GT(doc["matched"].get<int>(), 320);  // measured 379 of 399
  EXPECT_EQ(doc["strokes_a"].get<int>(), 399);

  const auto text = run_celkit(eval_tween_args(kid("lineart/frame_0030.png")));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("betweenit + spiral"), std::string::npos) << text.output;

  const auto only_kort = run_celkit(eval_tween_args(kid("lineart/frame_0030.png")) + " --matcher kort --json");
  ASSERT_EQ(only_kort.exit_code, 0) << only_kort.output;
  const auto k = nlohmann::json::parse(only_kort.output);
  ASSERT_EQ(k["methods"].size(), 4u);
  EXPECT_EQ(k["methods"][0]["method"], "kort + coons");
}

TEST(EvalCli, TweenRefusesATruthOfAnotherSizeAndAMissingFile) {
  const auto dir = test::scratch_dir("eval_tween");
  write_image(dir / "small.png", cv::Mat(40, 30, CV_8UC3, cv::Scalar::all(255)));
  test::expect_input_error(run_celkit(eval_tween_args((dir / "small.png").string())), "small.png",
                           dir / "nothing-written");
  EXPECT_EQ(run_celkit(eval_tween_args((dir / "missing.png").string())).exit_code, 2);
}

nlohmann::json eval_segment_json(const fs::path& library, const std::string& truth) {
  const auto r = run_celkit("eval segment --masks " + library.string() + " --truth " + truth + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(r.output);
}

TEST(EvalCli, SegmentScoresALibrarysFlagsAgainstTheTruth) {
  // The kid over wood by the paper's method loses 13 frames of 61 (IoU < 0.95); the manifest's
  // flags (low confidence, a mask at the frame's edge, an area jump) should find them.
  const auto dir = test::scratch_dir("eval_flags");
  std::string train = "segment train -o " + (dir / "m.json").string();
  for (const char* n : {"0000", "0030", "0060"})
    train += " --frame " + kid(std::string("scanned_wood/frames/frame_") + n + ".jpg") + " --labels " +
             kid(std::string("scanned_wood/scribbles/frame_") + n + ".png");
  ASSERT_EQ(run_celkit(train).exit_code, 0);
  for (const char* method : {"paper", "exposure"}) {
    const auto build = run_celkit("library build --model " + (dir / "m.json").string() + " --method " + method +
                                  " -o " + (dir / method).string() + " " + kid("scanned_wood/frames"));
    ASSERT_EQ(build.exit_code, 0) << build.output;
  }
  const auto paper = eval_segment_json(dir / "paper", kid("scanned_wood/truth"))["flags"];
  EXPECT_EQ(paper["bad"].get<int>(), 13);
  EXPECT_GE(paper["precision"].get<double>(), 0.8);  // measured 12 of 14 flagged are bad: 0.857
  EXPECT_GE(paper["recall"].get<double>(), 0.9);     // 12 of 13 bad are flagged: 0.923
  const auto exposure = eval_segment_json(dir / "exposure", kid("scanned_wood/truth"))["flags"];
  EXPECT_EQ(exposure["flagged"].get<int>(), 0);
  EXPECT_EQ(exposure["bad"].get<int>(), 0);
  EXPECT_TRUE(exposure["precision"].is_null());  // nothing flagged: no precision, not NaN
}

TEST(EvalCli, LibraryOfADrawingIsLineArtAndClosesItsOutline) {
  const auto dir = test::scratch_dir("eval_line_art");
  const fs::path drawing = test::data_dir() / "drawings" / "char2";
  ASSERT_EQ(run_celkit("segment train --labels " + (drawing / "labels.json").string() + " -o " +
                       (dir / "m.json").string()).exit_code, 0);
  fs::create_directories(dir / "truth");
  fs::copy_file(drawing / "mask.png", dir / "truth" / "image.png");  // matched by file stem
  // No --method: auto takes the drawing for line art (its ink covers 38 % of its silhouette).
  const auto build = run_celkit("library build --model " + (dir / "m.json").string() + " -o " +
                                (dir / "lib").string() + " " + (drawing / "image.png").string());
  ASSERT_EQ(build.exit_code, 0) << build.output;
  const auto doc = eval_segment_json(dir / "lib", (dir / "truth").string());
  EXPECT_GE(doc["mean_iou"].get<double>(), 0.955);  // measured 0.968 (exposure: 0.640)
  std::ifstream in(dir / "lib" / "manifest.json");
  const auto frame = nlohmann::json::parse(in)["frames"][0];
  EXPECT_GT(frame["closed_area"].get<long>(), 10000);  // the dress, the legs, the face: 19145 px
  EXPECT_GT(frame["confidence"].get<double>(), 0.99);
  EXPECT_EQ(frame["method"], "line-art");
}

}  // namespace
}  // namespace celkit
