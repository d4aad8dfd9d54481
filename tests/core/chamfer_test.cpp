#include <celkit/core/chamfer.h>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <celkit/core/error.h>

namespace celkit {
namespace {

std::vector<cv::Point2d> circle(double r, int n) {
  std::vector<cv::Point2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(r * std::cos(2 * std::numbers::pi * i / n), r * std::sin(2 * std::numbers::pi * i / n));
  return p;
}

TEST(Chamfer, ConcentricCirclesAreTheirRadiiApart) {
  const auto a = sample_closed_polylines({circle(10, 64)}), b = sample_closed_polylines({circle(13, 64)});
  const ChamferDistance d = chamfer_distance(a, b);
  EXPECT_NEAR(d.a_to_b, 3.0, 0.05);
  EXPECT_NEAR(d.b_to_a, 3.0, 0.05);
  EXPECT_EQ(chamfer_distance(a, a).mean(), 0.0);
  EXPECT_THROW(chamfer_distance({}, a), InputError);
}

TEST(Chamfer, SamplingFollowsTheEdges) {
  const auto points = sample_closed_polylines({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, 0.25);
  EXPECT_EQ(points.size(), 16u);
}

}  // namespace
}  // namespace celkit
