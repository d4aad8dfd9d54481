// `celkit tween` end to end on the kid's scans, and its answers to bad input.
#include <algorithm>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/stroke_graph.h>
#include <celkit/pipeline/evaluate_tween.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::run_celkit;

std::string kid(const std::string& rest) { return (test::data_dir() / "kid" / rest).string(); }

TEST(TweenCli, WritesGraphsSvgPngOnionSheetAndManifest) {
  const auto dir = test::scratch_dir("tween");
  const auto r = run_celkit("tween " + kid("lineart/frame_0000.png") + " " + kid("lineart/frame_0060.png") +
                            " --timing 0.25,0.5 -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"tween_01.json", "tween_02.svg", "tween_02.png", "key_a.json", "onion.png", "manifest.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  const StrokeGraph g = read_stroke_graph(dir / "out" / "tween_02.json");  // validates
  EXPECT_GT(g.strokes.size(), 300u);
  const cv::Mat png = read_image(dir / "out" / "tween_02.png");
  EXPECT_EQ(png.size(), cv::Size(576, 1008));
  EXPECT_LT(pipeline::animeinbet_chamfer(png, read_image(kid("lineart/frame_0030.png"))), 2.03);  // measured 1.99
  const auto manifest = read_json(dir / "out" / "manifest.json");
  bool listed = false;
  for (const auto& o : manifest["outputs"]) listed |= o["path"] == "tween_02.png" && o["t"].get<double>() == 0.5;
  EXPECT_TRUE(listed);
}

TEST(TweenCli, BadInputIsOneLineAndWritesNothing) {
  const auto dir = test::scratch_dir("tween_errors");
  write_image(dir / "small.png", cv::Mat(100, 80, CV_8U, cv::Scalar(255)));
  std::ofstream(dir / "bad_edits.json") << R"({"breakdown": {"t": 2, "key": "x.json"}})";
  // SVG keys beyond the stroke graph's limits: a canvas of a million pixels square, a point
  // at 1e300 (which would be drawn and written as it is).
  std::ofstream(dir / "vast.svg") << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1000000 1000000">)"
                                  << R"(<path d="M1 1 L2 2"/></svg>)";
  std::ofstream(dir / "far.svg") << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">)"
                                 << R"(<path d="M1e300 1 L2 2"/><path d="M10 10 L20 20"/></svg>)";
  const fs::path out = dir / "out";
  const auto tween = [&](const std::string& key_b, const std::string& extra) {
    return "tween " + kid("lineart/frame_0000.png") + " " + key_b + " " + extra + " -o " + out.string();
  };
  test::expect_input_errors({{tween(kid("lineart/frame_0060.png"), "--timing 1.5"), "timing"},
                             {tween((dir / "small.png").string(), ""), "small.png"},
                             {tween(kid("lineart/frame_0060.png"), "--edits " + (dir / "bad_edits.json").string()),
                              "bad_edits.json"},
                             {"tween " + (dir / "vast.svg").string() + " " + (dir / "vast.svg").string() + " -o " + out.string(),
                              "vast.svg"},
                             {"tween " + (dir / "far.svg").string() + " " + (dir / "far.svg").string() + " -o " + out.string(),
                              "far.svg"}},
                            out);
}

}  // namespace
}  // namespace celkit
