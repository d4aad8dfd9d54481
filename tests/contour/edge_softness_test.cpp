// Edge softness on cases with exact answers: a step has none; an edge blurred by a Gaussian of
// sigma has sigma / sqrt(pi); softening reaches the softness asked for and never sharpens.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/contour/edge_softness.h>

namespace celkit::contour {
namespace {

// A vertical edge at x = 40.3 whose profile is the Gaussian's integral of sigma (0: a step).
cv::Mat edge(double sigma) {
  cv::Mat a(60, 100, CV_32F);
  for (int x = 0; x < a.cols; ++x) {
    const double d = x - 40.3;
    const double v = sigma > 0 ? 0.5 * std::erfc(-d / (sigma * std::sqrt(2.0))) : (d >= 0 ? 1.0 : 0.0);
    a.col(x).setTo(v);
  }
  return a;
}

TEST(EdgeSoftness, AStepHasNoneAndAGaussianEdgeHasSigmaOverRootPi) {
  EXPECT_DOUBLE_EQ(edge_softness(edge(0)), 0);
  for (double sigma : {0.7, 1.0, 2.0}) EXPECT_NEAR(edge_softness(edge(sigma)), sigma / std::sqrt(M_PI), 0.01) << sigma;
  EXPECT_DOUBLE_EQ(edge_softness(cv::Mat(20, 20, CV_32F, cv::Scalar(1))), 0);  // no edge at all
}

TEST(EdgeSoftness, SofteningReachesTheTargetAndNeverSharpens) {
  cv::Mat disc(200, 200, CV_8U, cv::Scalar(0));
  cv::circle(disc, {100, 100}, 60, 255, cv::FILLED, cv::LINE_AA);
  cv::Mat coverage;
  disc.convertTo(coverage, CV_32F, 1.0 / 255);
  const double own = edge_softness(coverage);
  const cv::Mat soft = soften_edge(coverage, own + 0.15);
  EXPECT_NEAR(edge_softness(soft), own + 0.15, 0.005);
  EXPECT_NEAR(cv::sum(soft)[0], cv::sum(coverage)[0], 1.0);  // the same area, only spread
  const cv::Mat same = soften_edge(coverage, own - 0.05);
  EXPECT_EQ(cv::norm(same, coverage, cv::NORM_INF), 0);
}

}  // namespace
}  // namespace celkit::contour
