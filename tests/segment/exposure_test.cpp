// Exposure matching on images with exact answers: an image flickered by a known gain and offset
// per channel comes back to the original (to rounding), in 8 and 16 bits; a flat frame and a
// frame far from the reference are not remapped wholesale.
#include <celkit/segment/exposure.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace celkit::segment {
namespace {

cv::Mat random_rgb(int depth, double low, double high) {
  cv::Mat image(64, 80, CV_MAKETYPE(depth, 3));
  cv::RNG rng(7);
  rng.fill(image, cv::RNG::UNIFORM, cv::Scalar::all(low), cv::Scalar::all(high));
  return image;
}

// Each channel k scaled by gain[k] and shifted by offset[k] (in the depth's units).
cv::Mat flicker(const cv::Mat& image, cv::Vec3d gain, cv::Vec3d offset) {
  std::vector<cv::Mat> planes;
  cv::split(image, planes);
  for (int k = 0; k < 3; ++k) planes[k].convertTo(planes[k], planes[k].depth(), gain[k], offset[k]);
  cv::Mat out;
  cv::merge(planes, out);
  return out;
}

TEST(Exposure, StatisticsOfAConstantImage) {
  const ChannelStats s = channel_stats(cv::Mat(10, 10, CV_8UC3, cv::Scalar(51, 102, 255)));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.deviation[k], 0.0, 1e-6);
  EXPECT_NEAR(s.mean[0], 0.2, 1e-12);
  EXPECT_NEAR(s.mean[1], 0.4, 1e-12);
  EXPECT_NEAR(s.mean[2], 1.0, 1e-12);
}

TEST(Exposure, AFlickeredEightBitFrameComesBackToItsReference) {
  const cv::Mat reference = random_rgb(CV_8U, 40, 180);
  const cv::Mat flickered = flicker(reference, {1.08, 0.95, 1.12}, {6, -4, 10});
  const cv::Mat back = match_exposure(flickered, channel_stats(reference));
  EXPECT_LE(cv::norm(back, reference, cv::NORM_INF), 1.0);  // the flicker's own rounding
  EXPECT_GT(cv::norm(flickered, reference, cv::NORM_INF), 10.0);
}

TEST(Exposure, AFlickeredSixteenBitFrameComesBackToItsReference) {
  const cv::Mat reference = random_rgb(CV_16U, 10000, 45000);
  const cv::Mat flickered = flicker(reference, {0.93, 1.05, 1.1}, {900, -300, 0});
  const cv::Mat back = match_exposure(flickered, channel_stats(reference));
  EXPECT_LE(cv::norm(back, reference, cv::NORM_INF), 2.0);
}

TEST(Exposure, AFlatFrameIsLeftAsItIs) {
  const cv::Mat blank(16, 16, CV_8UC3, cv::Scalar(255, 255, 255));
  ChannelStats reference;
  reference.mean = {0.5, 0.4, 0.3};
  reference.deviation = {0.1, 0.1, 0.1};
  EXPECT_EQ(cv::norm(match_exposure(blank, reference), blank, cv::NORM_INF), 0.0);
}

TEST(Exposure, ACorrectionBeyondFlickerIsClamped) {
  const cv::Mat reference = random_rgb(CV_8U, 40, 180);
  const cv::Mat dark = flicker(reference, {0.5, 0.5, 0.5}, {0, 0, 0});  // half the exposure: not flicker
  const cv::Mat back = match_exposure(dark, channel_stats(reference));
  // The gain stops at 1.25 and the offset at 0.1 of full scale (25.5 levels).
  const ChannelStats d = channel_stats(dark), b = channel_stats(back);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.mean[k], 1.25 * d.mean[k] + 0.1, 2.0 / 255) << k;
}

TEST(Exposure, MeanStatisticsAverageTheFrames) {
  ChannelStats a, b;
  a.mean = {0.2, 0.4, 0.6}, a.deviation = {0.1, 0.1, 0.1};
  b.mean = {0.4, 0.4, 0.2}, b.deviation = {0.3, 0.1, 0.0};
  const ChannelStats m = mean_stats({a, b});
  EXPECT_NEAR(m.mean[0], 0.3, 1e-12);
  EXPECT_NEAR(m.mean[2], 0.4, 1e-12);
  EXPECT_NEAR(m.deviation[0], 0.2, 1e-12);
}

}  // namespace
}  // namespace celkit::segment
