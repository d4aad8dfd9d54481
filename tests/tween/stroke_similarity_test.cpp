// BetweenIT Sec. 3.2's E on cases with exact answers, and celkit's proximity term.
#include <celkit/tween/stroke_similarity.h>

#include <cmath>

#include <gtest/gtest.h>

namespace celkit::tween {
namespace {

Polyline parabola() {
  Polyline a;
  for (int i = 0; i <= 20; ++i) a.push_back({i * 5.0, 0.02 * (i * 5.0) * (i * 5.0)});
  return a;
}

TEST(StrokeSimilarity, IsZeroForACopyAndGrowsWithTheDifference) {
  const Polyline a = parabola();
  EXPECT_NEAR(stroke_similarity(a, a), 0.0, 1e-12);
  Polyline moved = a;
  for (auto& p : moved) p = 0.5 * p + cv::Point2d(7, 3);  // a similar copy: endpoint alignment undoes it
  const double el = arc_length(a) - arc_length(moved);
  EXPECT_NEAR(stroke_similarity(a, moved), el * el / std::pow(arc_length(a) + arc_length(moved), 2), 1e-9);
}

TEST(StrokeSimilarity, AReversedCopyMatchesOnlyWhenTraversedBackwards) {
  const Polyline a = parabola();
  const Polyline backwards(a.rbegin(), a.rend());
  const StrokeShape sa = stroke_shape(a), sb = stroke_shape(backwards);
  EXPECT_NEAR(stroke_similarity(sa, sb, true), 0.0, 1e-9);
  EXPECT_GT(stroke_similarity(sa, sb, false), 1e-3);  // aligned end to wrong end, the curve flips over
}

TEST(StrokeSimilarity, AStraightSegmentAgainstABentOneGivesTheAreaBetween) {
  // A = (0,0)-(100,0); B has the same ends and bends through (50, 10), so the alignment is the
  // identity. B's samples, even in arc length, sit above A's (equal x), so the quads between
  // them are trapezoids and E_A is the area B's samples close with A's chord (a little under the
  // triangle's 500: the bend falls between two samples).
  const Polyline a{{0, 0}, {100, 0}}, b{{0, 0}, {50, 10}, {100, 0}};
  const StrokeShape sa = stroke_shape(a), sb = stroke_shape(b);
  double area = 0;  // the polygon B's samples close with A's chord
  for (int i = 0; i + 1 < kShapeSamples; ++i) {
    area += 0.5 * (sb.samples[i].x * sb.samples[i + 1].y - sb.samples[i + 1].x * sb.samples[i].y);
  }
  const double la = 100, lb = 2 * std::hypot(50, 10);
  EXPECT_NEAR(stroke_similarity(sa, sb), (std::abs(area) + (la - lb) * (la - lb)) / ((la + lb) * (la + lb)), 1e-9);
}

TEST(StrokeDisplacement, IsTheMeanDistanceOverTheLengthsSquared) {
  const Polyline a = parabola();
  Polyline shifted = a;
  for (auto& p : shifted) p += cv::Point2d(30, 40);  // 50 px away everywhere
  const StrokeShape sa = stroke_shape(a), sb = stroke_shape(shifted);
  EXPECT_NEAR(stroke_displacement(sa, sa), 0.0, 1e-12);
  EXPECT_NEAR(stroke_displacement(sa, sb), std::pow(50.0 / (2 * arc_length(a)), 2), 1e-12);
  EXPECT_NEAR(stroke_similarity(sa, sb), 0.0, 1e-12);  // E alone ignores where the strokes lie
}

}  // namespace
}  // namespace celkit::tween
