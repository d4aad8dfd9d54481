// The kid keys 0 and 60 with their layer partitions, the true frame 30 held out at t = 0.5:
// celkit's raster inbetween against the baselines a user already has, scored in the same run.
#include <cstdio>

#include <gtest/gtest.h>

#include "celkit/core/image_io.h"
#include "celkit/core/rgba.h"
#include "celkit/pipeline/evaluate_inbetween.h"
#include "celkit/pipeline/inbetween_baselines.h"
#include "celkit/pipeline/raster_inbetween.h"
#include "support/test_support.h"

namespace celkit::pipeline {
namespace {

std::string kid(const char* folder, int frame) {
  char name[64];
  std::snprintf(name, sizeof name, "kid/%s/frame_%04d.png", folder, frame);
  return (test::data_dir() / name).string();
}

contour::LayerPartition kid_layers(int frame) {
  return contour::read_layer_partition(kid("layers", frame), test::data_dir() / "kid/layers/layers.json");
}

void print(const char* method, const InbetweenScores& s) {
  std::printf("%-22s IoU %.4f  PSNR %.2f dB  SSIM %.4f  edge CD %.3f px\n", method, s.iou, s.psnr, s.ssim, s.edge_chamfer);
}

TEST(KidInbetween, IdenticalKeysGiveTheKeyBack) {
  const cv::Mat key = read_image(kid("rgba", 30));
  const auto layers = kid_layers(30);
  const RasterFrame frame = RasterInbetween(key, key, layers, layers).at(0.5);
  ASSERT_EQ(frame.rgba.type(), CV_8UC4);
  const InbetweenScores s = score_inbetween(premultiply(straight_rgba(frame.rgba)), premultiply(straight_rgba(key)));
  print("identical keys", s);
  EXPECT_GT(s.iou, 0.999);  // measured 0.9997
  EXPECT_GT(s.psnr, 32.5);  // measured 33.1 dB: the soft edge comes from the contours, not the cutout's
}

TEST(KidInbetween, BeatsTheShapeAndDissolveBaselinesOnTheHeldOutMiddleFrame) {
  const cv::Mat a = read_image(kid("rgba", 0)), b = read_image(kid("rgba", 60));
  const cv::Mat truth = premultiply(straight_rgba(read_image(kid("rgba", 30))));
  const RasterFrame frame = RasterInbetween(a, b, kid_layers(0), kid_layers(60)).at(0.5);
  const InbetweenScores ours = score_inbetween(premultiply(straight_rgba(frame.rgba)), truth);
  print("celkit", ours);
  const std::pair<const char*, InbetweenScores> baselines[] = {
      {"nearest key", score_inbetween(nearest_key(a, b, 0.5), truth)},
      {"cross-dissolve", score_inbetween(cross_dissolve(a, b, 0.5), truth)},
      {"SDF blend + dissolve", score_inbetween(sdf_blend_dissolve(a, b, 0.5), truth)}};
  for (const auto& [name, s] : baselines) {
    print(name, s);
    EXPECT_GT(ours.iou, s.iou) << name;
    EXPECT_GT(ours.psnr, s.psnr) << name;
    EXPECT_GT(ours.ssim, s.ssim) << name;
    EXPECT_LT(ours.edge_chamfer, s.edge_chamfer) << name;
  }
  // What celkit reaches, less a tolerance for floating-point drift (measured 0.9934, 21.36 dB,
  // 0.885, 0.41 px). DIS optical-flow midpoint warping does better on PSNR and SSIM (22.6 dB,
  // 0.918; printed by `celkit eval inbetween`): see the closing note of issue 4.
  EXPECT_GT(ours.iou, 0.993);
  EXPECT_GT(ours.psnr, 21.0);
  EXPECT_GT(ours.ssim, 0.875);
  EXPECT_LT(ours.edge_chamfer, 0.45);
}

}  // namespace
}  // namespace celkit::pipeline
