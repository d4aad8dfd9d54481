#include <celkit/segment/lucas_kanade.h>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace celkit::segment {
namespace {

// A smooth random texture, so that the flow is defined everywhere.
cv::Mat texture(cv::Size size) {
  cv::Mat noise(size, CV_32F);
  cv::RNG rng(5);
  rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 3.0);
  cv::normalize(noise, noise, 0, 1, cv::NORM_MINMAX);
  return noise;
}

TEST(LucasKanade, RecoversAUniformShift) {
  const cv::Mat a = texture({160, 120});
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -2.5, 0, 1, 1.5);
  cv::Mat b;
  // b(x, y) = a(x - 2.5, y + 1.5): content moves by (+2.5, -1.5), so a(x) = b(x + (2.5, -1.5)).
  cv::warpAffine(a, b, shift, a.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REFLECT);
  const cv::Mat flow = lucas_kanade_flow(a, b);
  const cv::Rect inner(20, 20, 120, 80);
  const cv::Scalar mean = cv::mean(flow(inner));
  EXPECT_NEAR(mean[0], 2.5, 0.05);
  EXPECT_NEAR(mean[1], -1.5, 0.05);
}

TEST(LucasKanade, IdenticalFramesHaveZeroFlow) {
  const cv::Mat a = texture({64, 64});
  const cv::Mat flow = lucas_kanade_flow(a, a);
  EXPECT_LT(cv::norm(flow, cv::NORM_INF), 1e-6);
}

}  // namespace
}  // namespace celkit::segment
