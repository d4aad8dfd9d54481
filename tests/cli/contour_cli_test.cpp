// `celkit contour` end to end on the kid keys, and its answers to bad input.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/mask_metrics.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::run_celkit;

using test::kid;

std::string contour_args(const std::string& layers_b, const std::string& timing, const fs::path& out) {
  return "contour " + kid("rgba/frame_0000.png") + " " + kid("rgba/frame_0060.png") + " --layers-a " +
         kid("layers/frame_0000.png") + " --layers-b " + layers_b + " --layer-names " + kid("layers/layers.json") +
         " --timing " + timing + " -o " + out.string();
}


TEST(ContourCli, WritesLabelsContoursAndOverlay) {
  const auto dir = test::scratch_dir("contour");
  const auto r = run_celkit(contour_args(kid("layers/frame_0060.png"), "0.25,0.5", dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"labels_01.png", "labels_02.png", "contours_01.json", "contours_02.svg", "overlay.png", "manifest.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  const cv::Mat labels = read_image(dir / "out" / "labels_02.png");
  const cv::Mat truth = read_image(kid("layers/frame_0030.png"));
  ASSERT_EQ(labels.size(), truth.size());
  EXPECT_EQ(labels.type(), truth.type());
  double lo = 0, hi = 0;
  cv::minMaxLoc(labels, &lo, &hi);
  EXPECT_EQ(hi, 3);  // layer ids as in the partitions
  EXPECT_GE(iou(labels != 0, truth != 0), 0.992);  // measured 0.9932 (tests/contour/kid_contour_test.cpp)
  const auto manifest = read_json(dir / "out" / "manifest.json");
  bool listed = false;
  for (const auto& o : manifest["outputs"]) listed |= o["path"] == "labels_02.png" && o["t"].get<double>() == 0.5;
  EXPECT_TRUE(listed);
  const auto doc = read_json(dir / "out" / "contours_02.json");
  EXPECT_EQ(doc["t"].get<double>(), 0.5);
  ASSERT_EQ(doc["layers"].size(), 3u);
  for (const auto& layer : doc["layers"])
    for (const auto& polygon : layer["polygons"])
      for (const auto& p : polygon) EXPECT_TRUE(std::isfinite(p[0].get<double>()) && std::isfinite(p[1].get<double>()));
}

TEST(ContourCli, BadInputIsOneLineAndWritesNothing) {
  const auto dir = test::scratch_dir("contour_errors");
  cv::Mat small(100, 80, CV_8U, cv::Scalar(0));
  small(cv::Rect(10, 10, 30, 30)).setTo(1);
  write_image(dir / "small.png", small);
  cv::Mat no_arm = read_image(kid("layers/frame_0060.png"));
  no_arm.setTo(0, no_arm == 2);
  write_image(dir / "no_arm.png", no_arm);
  const fs::path out = dir / "out";
  test::expect_input_errors({{contour_args(kid("layers/frame_0060.png"), "1.5", out), "timing"},
                             {contour_args((dir / "small.png").string(), "0.5", out), "small.png"},
                             {contour_args((dir / "no_arm.png").string(), "0.5", out), "near arm"}},
                            out);
}

}  // namespace
}  // namespace celkit
