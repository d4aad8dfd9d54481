// `celkit vectorize` on a file and on several, and its answers to bad input.
#include <algorithm>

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
  EXPECT_NEAR(doc["methods"][0]["scores"]["chamfer_to_truth_px"].get<double>(), 0.449, 0.02);
  EXPECT_EQ(doc["ink"][0]["method"], "celkit");
  EXPECT_NEAR(doc["ink"][0]["iou"].get<double>(), 0.952, 0.01);
  EXPECT_GT(doc["ink"][0]["redraw_chamfer_x1e5"].get<double>(), 0);
  // Its JPEG noise is no mark: the redraw is nearer the marks (measured 0.73) than the scan (7.00).
  EXPECT_LT(doc["ink"][0]["redraw_marks_chamfer_x1e5"].get<double>(), 0.8);
  EXPECT_LT(doc["ink"][0]["redraw_marks_chamfer_x1e5"].get<double>(), doc["ink"][0]["redraw_chamfer_x1e5"].get<double>() - 5);
  EXPECT_EQ(doc["methods"][0]["scores"]["truth_strokes"], 24);
  // The points behind celkit's junction and end scores: as many missed as recall leaves out, as
  // many wrong as precision does, each a pixel position on the scan.
  const auto& scores = doc["methods"][0]["scores"];
  const auto& points = doc["points"];
  const double truth_junctions = doc["truth_junctions"].get<double>();
  EXPECT_NEAR(points["missed_junctions"].size(), truth_junctions * (1 - scores["junction_recall"].get<double>()), 1e-6);
  const double found = truth_junctions * scores["junction_recall"].get<double>();
  const double ours = found / scores["junction_precision"].get<double>();
  EXPECT_NEAR(points["wrong_junctions"].size(), ours - found, 1e-6);
  EXPECT_NEAR(points["missed_ends"].size(), doc["truth_ends"].get<double>() * (1 - scores["end_recall"].get<double>()), 1e-6);
  for (const auto& p : points["missed_junctions"]) {
    EXPECT_GE(p[0].get<double>(), 0);
    EXPECT_LT(p[0].get<double>(), 640);
  }
}

TEST(VectorizeCli, EvalOverFoldersScoresEveryKeyWithATruthAndTheirSpread) {
  // data/jostc/clean: 7 scans, 3 with an SVG of their stem (2-0, 4-0, 7-0). Each key scores as it
  // does alone, and the spread is over the three: junction F1 measured 0.833, 0.818, 0.709
  // (median 0.818, least 0.709).
  const auto dir = test::scratch_dir("eval_vectorize_set");
  const auto r = run_celkit("eval vectorize --scan " + data("jostc/clean/raster") + " --truth " + data("jostc/clean/svg") +
                            " --overlay " + (dir / "overlays").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output);
  ASSERT_EQ(doc["keys"].size(), 3u);
  EXPECT_EQ(doc["without_truth"].size(), 4u);
  std::vector<double> f1;
  for (const auto& key : doc["keys"]) f1.push_back(key["methods"][0]["scores"]["junction_f1"].get<double>());
  EXPECT_NE(doc["keys"][1]["scan"].get<std::string>().find("4-0.png"), std::string::npos);
  EXPECT_NEAR(f1[1], 0.818, 0.03);
  const auto& spread = doc["spread"][0];
  EXPECT_EQ(spread["figure"], "junction_f1");
  EXPECT_DOUBLE_EQ(spread["min"].get<double>(), *std::min_element(f1.begin(), f1.end()));
  EXPECT_DOUBLE_EQ(spread["max"].get<double>(), *std::max_element(f1.begin(), f1.end()));
  std::sort(f1.begin(), f1.end());
  EXPECT_DOUBLE_EQ(spread["median"].get<double>(), f1[1]);
  for (const char* stem : {"2-0", "4-0", "7-0"}) EXPECT_TRUE(fs::exists(dir / "overlays" / (std::string(stem) + "_overlay.png")));
  test::expect_input_errors({{"eval vectorize --scan " + data("jostc/clean/raster") + " --truth " + data("jostc/clean/svg/2-0.svg"),
                              "not a folder of SVG truths"},
                             {"eval vectorize --scan " + data("jostc/clean/raster") + " --truth " + data("kid"),
                              "no scan has an SVG of its stem"}},
                            dir / "none");
}

}  // namespace
}  // namespace celkit
