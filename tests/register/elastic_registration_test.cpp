// The elastic registration on exact cases: identical images register to no motion; a known
// smooth warp applied to a real frame (kid/rgba) is recovered; a rigid motion is found by the
// pre-alignment.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/register/elastic_registration.h>
#include "support/test_support.h"

namespace celkit::registration {
namespace {

cv::Mat kid_luminance(int frame) {
  char name[64];
  std::snprintf(name, sizeof name, "kid/rgba/frame_%04d.png", frame);
  return registration_luminance(read_image(test::data_dir() / name));
}

// A smooth bump of displacement: up to `amplitude` px, falling off over `radius` px.
cv::Mat bump_field(cv::Size size, cv::Point2d centre, double radius, cv::Point2d amplitude) {
  cv::Mat u(size, CV_32FC2);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double g = std::exp(-((x - centre.x) * (x - centre.x) + (y - centre.y) * (y - centre.y)) / (2 * radius * radius));
      u.at<cv::Vec2f>(y, x) = {static_cast<float>(amplitude.x * g), static_cast<float>(amplitude.y * g)};
    }
  }
  return u;
}

cv::Mat positions_of(const cv::Mat& u) {
  cv::Mat p(u.size(), CV_32FC2);
  for (int y = 0; y < u.rows; ++y)
    for (int x = 0; x < u.cols; ++x) p.at<cv::Vec2f>(y, x) = u.at<cv::Vec2f>(y, x) + cv::Vec2f(x, y);
  return p;
}

// Mean and largest distance between the found and the true source positions inside `mask`.
std::pair<double, double> endpoint_error(const cv::Mat& found, const cv::Mat& truth, const cv::Mat& mask) {
  double sum = 0, worst = 0;
  int n = 0;
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      if (!mask.at<uchar>(y, x)) continue;
      const double e = cv::norm(found.at<cv::Vec2f>(y, x) - truth.at<cv::Vec2f>(y, x));
      sum += e, worst = std::max(worst, e), ++n;
    }
  }
  return {sum / n, worst};
}

TEST(ElasticRegistration, IdenticalImagesRegisterToNoMotion) {
  const cv::Mat image = kid_luminance(30);
  const Registration r = register_elastic(image, image);
  double lo = 0, hi = 0;
  cv::minMaxLoc(r.displacement.reshape(1), &lo, &hi);
  EXPECT_LT(std::max(-lo, hi), 1e-3);
  EXPECT_TRUE(cv::Matx23d(1, 0, 0, 0, 1, 0) == r.rigid);
  EXPECT_EQ(r.distance_after, 0.0);
}

TEST(ElasticRegistration, RecoversAKnownSmoothWarpOfARealFrame) {
  const cv::Mat source = kid_luminance(30);
  const cv::Mat mask = source < 0.98f;  // the character, where the picture pins the field
  const cv::Mat truth = positions_of(bump_field(source.size(), {290, 420}, 110, {6, -4}));
  cv::Mat destination;
  cv::remap(source, destination, truth, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  ElasticOptions options;
  options.rigid = false;
  const Registration r = register_elastic(source, destination, options);
  const auto [mean, worst] = endpoint_error(r.source_positions(), truth, mask);
  std::printf("known warp (up to 7.2 px): mean endpoint error %.3f px, worst %.3f px; SSD %.1f -> %.1f, %d steps\n",
              mean, worst, r.distance_before, r.distance_after, r.iterations);
  EXPECT_LT(mean, 0.5);  // measured 0.451 px
  EXPECT_LT(r.distance_after, 0.05 * r.distance_before);  // measured 0.019
}

// The same warp, with a dark block painted over part of the destination (a layer in front, say):
// unweighted, the field around the block is pulled towards it; with the block weighted 0, the
// field around it is the one the picture gives without any block.
TEST(ElasticRegistration, PixelsOfWeightZeroPullNothing) {
  const cv::Mat source = kid_luminance(30);
  const cv::Mat truth = positions_of(bump_field(source.size(), {290, 420}, 110, {6, -4}));
  cv::Mat destination;
  cv::remap(source, destination, truth, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  const cv::Mat clean = destination.clone();
  const cv::Rect block(250, 380, 70, 70);
  destination(block).setTo(0.1f);
  cv::Mat weight_d(source.size(), CV_32F, cv::Scalar(1));
  weight_d(block).setTo(0.0f);
  const cv::Mat weight_s(source.size(), CV_32F, cv::Scalar(1));
  cv::Mat near(source.size(), CV_8U, cv::Scalar(0));  // 20 px around the block, on the character
  near(cv::Rect(block.x - 20, block.y - 20, block.width + 40, block.height + 40)).setTo(255);
  near(block).setTo(0);
  near &= source < 0.98f;
  ElasticOptions options;
  options.rigid = false;
  const auto plain = endpoint_error(register_elastic(source, destination, options).source_positions(), truth, near);
  const auto weighted =
      endpoint_error(register_elastic(source, destination, options, weight_s, weight_d).source_positions(), truth, near);
  const auto none = endpoint_error(register_elastic(source, clean, options).source_positions(), truth, near);
  std::printf("block over the destination: mean endpoint error around it %.3f px unweighted, %.3f px weighted, %.3f without the block\n",
              plain.first, weighted.first, none.first);
  // Measured 3.29 px unweighted, 2.12 weighted, 2.08 with no block at all (the picture pins the
  // field only loosely there).
  EXPECT_GT(plain.first, none.first + 0.8);
  EXPECT_LT(weighted.first, none.first + 0.15);
  EXPECT_THROW(register_elastic(source, destination, options, weight_s, cv::Mat()), InputError);
}

TEST(ElasticRegistration, PreAlignmentFindsARigidMotion) {
  const cv::Mat source = kid_luminance(0);
  // destination(x) = source(P x): P turns 8 degrees about the image centre and shifts (12, -9).
  const cv::Point2f centre(source.cols / 2.0f, source.rows / 2.0f);
  cv::Mat p = cv::getRotationMatrix2D(centre, 8, 1.0);
  p.at<double>(0, 2) += 12, p.at<double>(1, 2) -= 9;
  cv::Mat destination;
  cv::warpAffine(source, destination, p, source.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  const Registration r = register_elastic(source, destination);
  const cv::Mat truth = [&] {
    cv::Mat t(source.size(), CV_32FC2);
    for (int y = 0; y < t.rows; ++y)
      for (int x = 0; x < t.cols; ++x) {
        const cv::Matx23d m(p);
        t.at<cv::Vec2f>(y, x) = {static_cast<float>(m(0, 0) * x + m(0, 1) * y + m(0, 2)),
                                 static_cast<float>(m(1, 0) * x + m(1, 1) * y + m(1, 2))};
      }
    return t;
  }();
  const auto [mean, worst] = endpoint_error(r.source_positions(), truth, source < 0.98f);
  const auto [rigid_mean, rigid_worst] = [&] {
    Registration rigid_only = r;
    rigid_only.displacement.setTo(0);
    return endpoint_error(rigid_only.source_positions(), truth, source < 0.98f);
  }();
  std::printf("rigid 8 deg + (12, -9) px: rigid part alone %.3f px mean, with the elastic field %.3f px (worst %.3f)\n",
              rigid_mean, mean, worst);
  EXPECT_LT(rigid_mean, 0.4);  // measured 0.270 px
  EXPECT_LT(mean, 0.45);       // measured 0.393 px: the field adds a little to the rigid part's error
}

// The kid's keys 0 and 60 (an arm and the head turn, the body barely moves). ECC runs on images
// shrunk to 256 px, where thin lines blur into their fills; a motion judged there made the pair
// worse at full size (half SSD 3110 -> 3164 for 0 -> 60). Judged at full size, the
// pre-alignment never makes a pair worse than no motion.
TEST(ElasticRegistration, PreAlignmentNeverMakesARealPairWorseAtFullSize) {
  for (const auto& [a, b] : {std::pair{0, 60}, std::pair{60, 0}, std::pair{0, 30}}) {
    const Registration r = register_elastic(kid_luminance(a), kid_luminance(b));
    EXPECT_LE(r.distance_rigid, r.distance_before) << a << " -> " << b;
    EXPECT_LT(r.distance_after, 0.5 * r.distance_before) << a << " -> " << b;
  }
}

}  // namespace
}  // namespace celkit::registration
