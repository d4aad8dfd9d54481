// `celkit vectorize` on a file and on several, and its answers to bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/stroke_graph.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::run_celkit;

std::string data(const std::string& rest) { return (test::data_dir() / rest).string(); }

TEST(VectorizeCli, OneScanToAJsonFileAndSeveralToAFolder) {
  const auto dir = test::scratch_dir("vectorize");
  auto r = run_celkit("vectorize " + data("kid/lineart/frame_0000.png") + " -o " + (dir / "k.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const StrokeGraph g = read_stroke_graph(dir / "k.json");  // validates
  EXPECT_EQ(g.width, 576);
  EXPECT_GT(g.strokes.size(), 123u);
  EXPECT_TRUE(fs::exists(dir / "k.svg") && fs::exists(dir / "k_overlay.png"));

  r = run_celkit("vectorize " + data("jostc/clean/raster/2-0.png") + " " + data("jostc/clean/raster/2-1.png") + " -o " +
                 (dir / "set").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"2-0.json", "2-1.json", "2-1.svg", "2-0_overlay.png", "manifest.json"}) EXPECT_TRUE(fs::exists(dir / "set" / f)) << f;
  EXPECT_EQ(read_json(dir / "set" / "manifest.json")["outputs"].size(), 6u);
}

TEST(VectorizeCli, BlankIsEmptyBlackAndMisuseAreErrors) {
  const auto dir = test::scratch_dir("vectorize_errors");
  write_image(dir / "blank.png", cv::Mat(60, 80, CV_8UC3, cv::Scalar(245, 240, 230)));
  write_image(dir / "black.png", cv::Mat(60, 80, CV_8UC3, cv::Scalar(0, 0, 0)));
  auto r = run_celkit("vectorize " + (dir / "blank.png").string() + " -o " + (dir / "blank.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(read_stroke_graph(dir / "blank.json").strokes.empty());

  r = run_celkit("vectorize " + (dir / "black.png").string() + " -o " + (dir / "black.json").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("black.png"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "black.json"));

  r = run_celkit("vectorize " + (dir / "blank.png").string() + " " + (dir / "blank.png").string() + " -o " +
                 (dir / "two.json").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("one scan"), std::string::npos) << r.output;
}

TEST(VectorizeCli, EvalScoresCelkitAndThePlainSkeletonInOneRun) {
  const auto dir = test::scratch_dir("eval_vectorize");
  const auto r = run_celkit("eval vectorize --scan " + data("jostc/clean/raster/4-0.png") + " --truth " +
                            data("jostc/clean/svg/4-0.svg") + " --overlay " + (dir / "scores.png").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_image(dir / "scores.png").size(), read_image(data("jostc/clean/raster/4-0.png")).size());
  const auto doc = nlohmann::json::parse(r.output);
  ASSERT_EQ(doc["methods"].size(), 2u);
  EXPECT_EQ(doc["methods"][0]["method"], "celkit");
  EXPECT_EQ(doc["methods"][1]["method"], "plain skeleton");
  // The same figures as tests/pipeline/vectorize_quality_test.cpp.
  EXPECT_NEAR(doc["methods"][0]["scores"]["chamfer_to_truth_px"].get<double>(), 0.456, 0.02);
  EXPECT_EQ(doc["ink"][0]["method"], "celkit");
  EXPECT_NEAR(doc["ink"][0]["iou"].get<double>(), 0.950, 0.01);
  EXPECT_GT(doc["ink"][0]["redraw_chamfer_x1e5"].get<double>(), 0);
  // Its JPEG noise on blank paper is no mark: the redraw is nearer the marks (measured 2.92 / 7.00).
  EXPECT_LT(doc["ink"][0]["redraw_marks_chamfer_x1e5"].get<double>(), doc["ink"][0]["redraw_chamfer_x1e5"].get<double>() - 2);
  EXPECT_EQ(doc["methods"][0]["scores"]["truth_strokes"], 24);
}

}  // namespace
}  // namespace celkit
