// `celkit inbetween` end to end on the kid keys, and its answers to bad input.
#include <algorithm>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/rgba.h>
#include <celkit/pipeline/evaluate_inbetween.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::run_celkit;

using test::kid;

std::string inbetween_args(const std::string& key_b, const std::string& timing, const fs::path& out) {
  return "inbetween " + kid("rgba/frame_0000.png") + " " + key_b + " --layers-a " + kid("layers/frame_0000.png") +
         " --layers-b " + kid("layers/frame_0060.png") + " --layer-names " + kid("layers/layers.json") +
         " --timing " + timing + " -o " + out.string();
}

TEST(InbetweenCli, WritesRgbaFramesPreviewAndManifest) {
  const auto dir = test::scratch_dir("inbetween");
  const auto r = run_celkit(inbetween_args(kid("rgba/frame_0060.png"), "0.25,0.5", dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"inbetween_01.png", "inbetween_02.png", "preview.png", "manifest.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  const cv::Mat frame = read_image(dir / "out" / "inbetween_02.png");
  ASSERT_EQ(frame.type(), CV_8UC4);  // the keys' depth, RGBA
  const auto s = pipeline::score_inbetween(premultiply(straight_rgba(frame)),
                                           premultiply(straight_rgba(read_image(kid("rgba/frame_0030.png")))));
  EXPECT_GT(s.iou, 0.993);   // measured 0.9934 (tests/pipeline/kid_inbetween_test.cpp)
  EXPECT_GT(s.psnr, 21.0);   // measured 21.36 dB
  const auto manifest = read_json(dir / "out" / "manifest.json");
  bool listed = false;
  for (const auto& o : manifest["outputs"]) listed |= o["path"] == "inbetween_02.png" && o["t"].get<double>() == 0.5;
  EXPECT_TRUE(listed);
  ASSERT_EQ(manifest["registrations"].size(), 3u);
  for (const auto& g : manifest["registrations"])
    EXPECT_LT(g["er1"]["distance_after"].get<double>(), g["er1"]["distance_before"].get<double>());
}

TEST(InbetweenCli, BadInputIsOneLineAndWritesNothing) {
  const auto dir = test::scratch_dir("inbetween_errors");
  const cv::Mat key = read_image(kid("rgba/frame_0060.png"));
  cv::Mat smaller = key(cv::Rect(0, 0, key.cols - 2, key.rows)).clone(), rgb;
  write_image(dir / "smaller.png", smaller);
  cv::cvtColor(key, rgb, cv::COLOR_RGBA2RGB);
  write_image(dir / "rgb.png", rgb);
  const fs::path out = dir / "out";
  test::expect_input_errors({{inbetween_args(kid("rgba/frame_0060.png"), "0", out), "timing"},
                             {inbetween_args((dir / "smaller.png").string(), "0.5", out), "smaller.png"},
                             {inbetween_args((dir / "rgb.png").string(), "0.5", out), "rgb.png"}},
                            out);
}

}  // namespace
}  // namespace celkit
