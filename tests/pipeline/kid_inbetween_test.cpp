// Raster inbetweens against the true middle frame, with the baselines a user already has scored
// in the same run: the kid keys 0 and 60 with their layer partitions (frame 30 held out), and a
// real character turned by a known rigid motion.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/rgba.h>
#include <celkit/pipeline/evaluate_inbetween.h>
#include <celkit/pipeline/raster_inbetween.h>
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

// The baselines a user already has, scored against the truth, and printed.
std::vector<MethodScores> baselines(const cv::Mat& a, const cv::Mat& b, const cv::Mat& truth) {
  auto out = score_baselines(a, b, truth, 0.5);
  for (const auto& [name, s] : out) print(name.c_str(), s);
  return out;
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
  for (const auto& [name, s] : baselines(a, b, truth)) {
    if (name == "DIS flow midpoint") continue;  // ahead here: see below
    EXPECT_GT(ours.iou, s.iou) << name;
    EXPECT_GT(ours.psnr, s.psnr) << name;
    EXPECT_GT(ours.ssim, s.ssim) << name;
    EXPECT_LT(ours.edge_chamfer, s.edge_chamfer) << name;
  }
  // What celkit reaches, less a tolerance for floating-point drift (measured 0.9934, 21.46 dB,
  // 0.892, 0.40 px; with each layer's own registrations only, 21.36 dB, 0.885, 0.41 px). DIS
  // optical-flow midpoint warping does better on every figure here (22.6 dB, 0.918, printed
  // above; IoU by 0.0003).
  EXPECT_GT(ours.iou, 0.993);
  EXPECT_GT(ours.psnr, 21.2);
  EXPECT_GT(ours.ssim, 0.885);
  EXPECT_LT(ours.edge_chamfer, 0.45);
  // Sec. 4.3's rule took the character's registration for at least one layer (the body).
  bool character = false;
  for (const auto& layer : frame.layers) character |= layer.whole_character;
  EXPECT_TRUE(character);
}

// A real character (morevna's Sita, CC0) turned by 0, 8 and 16 degrees about the picture's centre
// and shifted by 0, (15, 6) and (30, 12) px: keys at 0 and 16 degrees, the truth at 8. A motion
// larger than the kid's, one layer (the matte).
TEST(RigidInbetween, ALargerTurnOfARealCharacterBeatsEveryBaseline) {
  const cv::Mat sita = read_image(test::data_dir() / "morevna/sita_front_rgba.png");
  cv::Mat canvas;
  cv::copyMakeBorder(sita, canvas, 60, 60, 60, 60, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  const auto turned = [&](int k) {
    cv::Mat r = cv::getRotationMatrix2D(cv::Point2f(canvas.cols / 2.0f, canvas.rows / 2.0f), 8.0 * k, 1.0), out;
    r.at<double>(0, 2) += 15 * k, r.at<double>(1, 2) += 6 * k;
    cv::warpAffine(canvas, out, r, canvas.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    return out;
  };
  const auto layers = [](const cv::Mat& rgba) {
    contour::LayerPartition p;
    cv::Mat alpha;
    cv::extractChannel(rgba, alpha, 3);
    cv::Mat(alpha > 127).convertTo(p.labels, CV_16U, 1.0 / 255);
    p.depth = CV_8U;
    p.layers = {{1, "character"}};
    return p;
  };
  const cv::Mat a = turned(0), b = turned(2), truth = premultiply(straight_rgba(turned(1)));
  const RasterFrame frame = RasterInbetween(a, b, layers(a), layers(b)).at(0.5);
  const InbetweenScores ours = score_inbetween(premultiply(straight_rgba(frame.rgba)), truth);
  print("celkit", ours);
  for (const auto& [name, s] : baselines(a, b, truth)) {
    EXPECT_GT(ours.iou, s.iou) << name;
    EXPECT_GT(ours.psnr, s.psnr) << name;
  }
  EXPECT_GT(ours.iou, 0.996);  // measured 0.9969; DIS 0.952
  EXPECT_GT(ours.psnr, 27.0);  // measured 27.54 dB; DIS 15.2 dB
}

}  // namespace
}  // namespace celkit::pipeline
