// BetweenIT Sec. 3.4.1 on cases with exact answers: an endpoint whose incident strokes turn and
// scale together moves on the logarithmic spiral of that similarity about its fixed point; a
// translation moves linearly; a loop has no direction; a guide stroke is retrofit exactly.
#include <celkit/tween/spiral_motion.h>

#include <cmath>
#include <complex>

#include <gtest/gtest.h>

namespace celkit::tween {
namespace {

using C = std::complex<double>;
cv::Point2d point(C c) { return {c.real(), c.imag()}; }

// The similarity p -> F + m (p - F).
cv::Point2d about(C centre, C m, cv::Point2d p) { return point(centre + m * (C(p.x, p.y) - centre)); }

TEST(SpiralMotion, ASimilarityOfTheIncidentStrokesIsItsSpiral) {
  const C centre(120, -40), m = std::polar(1.3, 0.7);
  const cv::Point2d a0(10, 20), b0(60, 35), c0(-15, 80);
  const std::vector<IncidentStroke> incident{{b0, about(centre, m, b0), 50, 65}, {c0, about(centre, m, c0), 70, 91}};
  const SpiralMotion s = spiral_motion(a0, about(centre, m, a0), incident);
  ASSERT_FALSE(s.linear);
  EXPECT_NEAR(s.angle, 0.7, 1e-12);
  EXPECT_NEAR(s.scale, 1.3, 1e-12);
  EXPECT_NEAR(cv::norm(s.centre - point(centre)), 0.0, 1e-9);
  for (const double t : {0.0, 0.25, 0.5, 1.0}) {
    const C mt = std::pow(1.3, t) * std::polar(1.0, 0.7 * t);
    EXPECT_NEAR(cv::norm(s.at(t) - about(centre, mt, a0)), 0.0, 1e-9) << "t = " << t;
  }
  EXPECT_NEAR(cv::norm(s.at(1) - s.end), 0.0, 1e-9);
}

TEST(SpiralMotion, AnglesAndScalesAreWeightedByArcLength) {
  // Eq. 1: one stroke turns by 0.2 at length 10 + 10, the other by 0.5 at 30 + 30.
  const cv::Point2d a(0, 0), b(10, 0);
  const std::vector<IncidentStroke> incident{{b, point(std::polar(10.0, 0.2)), 10, 10},
                                             {b, point(std::polar(20.0, 0.5)), 30, 30}};
  const SpiralMotion s = spiral_motion(a, a, incident);
  EXPECT_NEAR(s.angle, (20 * 0.2 + 60 * 0.5) / 80, 1e-12);
  EXPECT_NEAR(s.scale, (20 * 1.0 + 60 * 2.0) / 80, 1e-12);
}

TEST(SpiralMotion, ATranslationMovesLinearlyAndALoopHasNoDirection) {
  const cv::Point2d d(25, -8), a0(3, 4), b0(40, 10);
  const SpiralMotion shift = spiral_motion(a0, a0 + d, {{b0, b0 + d, 20, 20}});
  EXPECT_TRUE(shift.linear);
  EXPECT_NEAR(cv::norm(shift.at(0.4) - (a0 + 0.4 * d)), 0.0, 1e-12);
  // The loop's other end is the endpoint itself: left out, so nothing is left and it is linear.
  const SpiralMotion loop = spiral_motion(a0, a0 + d, {{a0, a0 + d, 30, 30}});
  EXPECT_TRUE(loop.linear);
  EXPECT_NEAR(cv::norm(loop.at(0.5) - (a0 + 0.5 * d)), 0.0, 1e-12);
}

TEST(SpiralMotion, AGuideIsRetrofitByOneSimilarityAndFollowedByArcLength) {
  const Polyline guide{{0, 0}, {10, 10}, {20, 0}};
  const cv::Point2d start(100, 100), end(100, 140);  // the guide's chord turned 90 degrees, doubled
  const Polyline path = retrofit_trajectory(guide, start, end);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path.front(), start);
  EXPECT_EQ(path.back(), end);
  EXPECT_NEAR(cv::norm(path[1] - cv::Point2d(80, 120)), 0.0, 1e-12);  // (10, 10) turned and doubled
  SpiralMotion s;
  s.start = start, s.end = end, s.path = path;
  EXPECT_NEAR(cv::norm(s.at(0.5) - path[1]), 0.0, 1e-12);  // half the arc length: the middle vertex
  EXPECT_NEAR(cv::norm(s.at(0.25) - 0.5 * (start + path[1])), 0.0, 1e-12);
}

}  // namespace
}  // namespace celkit::tween
