// Raster inbetweens against the true middle frame, with the baselines a user already has scored
// in the same run: the kid keys 0 and 60 with their layer partitions (frame 30 held out), and a
// real character turned by a known rigid motion.
#include <cstdio>
#include <string>
#include <utility>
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
  // Every pixel is still (register/still_pixels.h): the key itself, the scores' 99 dB. Without
  // that step, 0.9997 and 34.5 dB.
  EXPECT_GT(s.iou, 0.9999);
  EXPECT_GT(s.psnr, 98.0);
}

TEST(KidInbetween, BeatsTheShapeAndDissolveBaselinesOnTheHeldOutMiddleFrame) {
  const cv::Mat a = read_image(kid("rgba", 0)), b = read_image(kid("rgba", 60));
  const cv::Mat truth = premultiply(straight_rgba(read_image(kid("rgba", 30))));
  const RasterFrame frame = RasterInbetween(a, b, kid_layers(0), kid_layers(60)).at(0.5);
  const InbetweenScores ours = score_inbetween(premultiply(straight_rgba(frame.rgba)), truth);
  print("celkit", ours);
  for (const auto& [name, s] : baselines(a, b, truth)) {  // DIS is the nearest: 0.9937, 22.64 dB, 0.918, 0.30 px
    EXPECT_GT(ours.iou, s.iou) << name;
    EXPECT_GT(ours.psnr, s.psnr) << name;
    EXPECT_GT(ours.ssim, s.ssim) << name;
    EXPECT_LT(ours.edge_chamfer, s.edge_chamfer) << name;
  }
  // What celkit reaches, less a tolerance for floating-point drift (measured 0.9945, 22.73 dB,
  // 0.919, 0.292 px; before the still pixels and the shadow carried, 0.9943, 22.29 dB, 0.910,
  // 0.34 px; before the occlusion weights, the seams, the keys' edge softness and the blend of
  // both registrations: 0.9934, 21.48 dB, 0.893, 0.39 px).
  EXPECT_GT(ours.iou, 0.994);
  EXPECT_GT(ours.psnr, 22.6);
  EXPECT_GT(ours.ssim, 0.915);
  EXPECT_LT(ours.edge_chamfer, 0.31);
}

// A partition of an image of `size` with `layers` and no pixel labelled yet.
contour::LayerPartition unlabelled(cv::Size size, std::vector<contour::LayerInfo> layers) {
  contour::LayerPartition p;
  p.labels = cv::Mat(size, CV_16U, cv::Scalar(0));
  p.depth = CV_8U;
  p.layers = std::move(layers);
  return p;
}

// The inbetween at t = 0.5 of the keys that `key(x, rgba)` draws at x = xa and x = xb, and its alpha.
template <class Key>
std::pair<RasterFrame, cv::Mat> halfway(const Key& key, int xa, int xb) {
  cv::Mat a, b;
  const contour::LayerPartition la = key(xa, a), lb = key(xb, b);
  std::pair<RasterFrame, cv::Mat> out{RasterInbetween(a, b, la, lb).at(0.5), cv::Mat()};
  cv::extractChannel(out.first.rgba, out.second, 3);
  return out;
}

// A grey card with a red square in front of it that slides 10 px between the keys. In each key
// the card's layer has a hole where the square is; at t the card's contour and the square's need
// not meet exactly, and the card's edge along the square was never an outline: the composite is
// whole over the card (without filling the gap, 29 pixels of it were not covered whole).
TEST(RasterInbetween, LayersMeetWhereTheKeysLayersMet) {
  const auto key = [](int square_x, cv::Mat& rgba) {
    rgba = cv::Mat(160, 220, CV_8UC4, cv::Scalar::all(0));
    contour::LayerPartition p = unlabelled(rgba.size(), {{1, "card"}, {2, "square"}});
    const cv::Rect card(40, 30, 140, 100), square(square_x, 60, 30, 40);
    rgba(card).setTo(cv::Scalar(120, 120, 120, 255));
    p.labels(card).setTo(1);
    rgba(square).setTo(cv::Scalar(220, 30, 30, 255));
    p.labels(square).setTo(2);
    return p;
  };
  const auto [frame, alpha] = halfway(key, 75, 85);
  const cv::Mat inside = alpha(cv::Rect(44, 34, 132, 92));  // the card, less the edge's ramp
  double lo = 0;
  cv::minMaxLoc(inside, &lo);
  EXPECT_EQ(lo, 255) << cv::countNonZero(inside < 255) << " pixels of the card not covered whole";
  // The square is halfway, red, and the card grey around it.
  const cv::Vec4b square = frame.rgba.at<cv::Vec4b>(80, 95), card = frame.rgba.at<cv::Vec4b>(80, 150);
  EXPECT_EQ(square[3], 255);
  EXPECT_GT(square[0], 180);
  EXPECT_NEAR(card[0], 120, 10);
}

// A card with a drop shadow, grey at 40 % below and right of it outside its layer, slides 20 px
// between the keys: at t = 0.5 the shadow is there, 10 px on, as dark as in the keys (without
// carrying what lies outside the layers, it was gone).
TEST(RasterInbetween, ADropShadowOutsideTheLayersMovesWithTheCharacter) {
  const auto key = [](int x, cv::Mat& rgba) {
    rgba = cv::Mat(160, 240, CV_8UC4, cv::Scalar::all(0));
    contour::LayerPartition p = unlabelled(rgba.size(), {{1, "card"}});
    const cv::Rect card(x, 40, 100, 70);
    rgba(card + cv::Point(4, 4)).setTo(cv::Scalar(40, 40, 40, 102));
    rgba(card).setTo(cv::Scalar(200, 160, 90, 255));
    p.labels(card).setTo(1);
    return p;
  };
  const auto [frame, alpha] = halfway(key, 50, 70);
  // The shadow's strip below the card at t (card at x 60..160, y 40..110; shadow to y 114).
  const double below = cv::mean(alpha(cv::Rect(70, 111, 80, 2)))[0];
  const double right = cv::mean(alpha(cv::Rect(161, 50, 2, 50)))[0];
  EXPECT_NEAR(below, 102, 15);
  EXPECT_NEAR(right, 102, 15);
  EXPECT_LT(cv::mean(alpha(cv::Rect(70, 118, 80, 4)))[0], 5);  // and nothing beyond it
  const cv::Vec4b shadow = frame.rgba.at<cv::Vec4b>(112, 110);
  EXPECT_NEAR(shadow[0], 40, 10);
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
  EXPECT_GT(ours.iou, 0.996);  // measured 0.9970; DIS 0.952
  EXPECT_GT(ours.psnr, 27.0);  // measured 27.26 dB (27.68 with Sec. 4.3's pick of one registration); DIS 15.2 dB
}

}  // namespace
}  // namespace celkit::pipeline
