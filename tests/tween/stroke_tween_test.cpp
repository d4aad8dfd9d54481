// BetweenIT's composite interpolation on cases with exact answers: a drawing moved by a similarity
// is interpolated by the same similarity taken part way (the spiral), a pure translation moves
// linearly, identical keys give the key back, the twister warp keeps the ends and sets the end
// tangents.
#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include <celkit/tween/stroke_deformation.h>
#include <celkit/tween/stroke_tween.h>
#include "support/test_support.h"
#include "tween/drawings.h"

namespace celkit::tween {
namespace {

using C = std::complex<double>;

cv::Point2d apply(C m, C c, cv::Point2d p) {
  const C q = m * C(p.x, p.y) + c;
  return {q.real(), q.imag()};
}

double largest_gap(const StrokeGraph& x, const StrokeGraph& y, const std::function<cv::Point2d(cv::Point2d)>& f) {
  EXPECT_EQ(x.strokes.size(), y.strokes.size());
  double worst = 0;
  for (std::size_t s = 0; s < x.strokes.size(); ++s) {
    EXPECT_EQ(x.strokes[s].points.size(), y.strokes[s].points.size());
    for (std::size_t i = 0; i < x.strokes[s].points.size(); ++i)
      worst = std::max(worst, cv::norm(f(x.strokes[s].points[i].position) - y.strokes[s].points[i].position));
  }
  return worst;
}

TEST(StrokeTween, ASimilarityIsInterpolatedByThatSimilarityTakenPartWay) {
  // Turn 0.6 rad, scale 1.1, shift. (E penalises the length change of a scaled copy, so a larger
  // scale would make another stroke of this small drawing the more similar one.)
  const C m = std::polar(1.1, 0.6), c(40, -25);
  const auto identity = [](cv::Point2d p) { return p; };
  const StrokeGraph a = shapes::drawing(identity), b = shapes::drawing([&](cv::Point2d p) { return apply(m, c, p); });
  const StrokeTween tween(a, b);
  ASSERT_EQ(tween.matching().matches().size(), 4u);
  const StrokeGraph start = tween.at(0);
  const C fixed = c / (1.0 - m);  // F: M(F) = F
  for (const double t : {0.25, 0.5, 0.75, 1.0}) {
    const C mt = std::pow(std::abs(m), t) * std::polar(1.0, t * std::arg(m));
    const double gap = largest_gap(start, tween.at(t), [&](cv::Point2d p) { return apply(mt, fixed - mt * fixed, p); });
    EXPECT_LT(gap, 1e-6) << "t = " << t;
  }
}

TEST(StrokeTween, PureTranslationMovesLinearly) {
  const cv::Point2d d(37, -12);
  const StrokeGraph a = shapes::drawing([](cv::Point2d p) { return p; }), b = shapes::drawing([&](cv::Point2d p) { return p + d; });
  const StrokeTween tween(a, b);
  const StrokeGraph start = tween.at(0);
  for (const double t : {0.3, 0.5, 0.9}) EXPECT_LT(largest_gap(start, tween.at(t), [&](cv::Point2d p) { return p + t * d; }), 1e-9);
}

TEST(StrokeTween, TheTracedInbetweenNamesEachStrokesVerticesInBothKeys) {
  // Under a translation the inbetween at t is key A's smooth strokes moved by t d: its vertex i
  // came from that vertex less t d in key A and plus (1 - t) d in key B.
  const cv::Point2d d(37, -12);
  const StrokeGraph a = shapes::drawing([](cv::Point2d p) { return p; }), b = shapes::drawing([&](cv::Point2d p) { return p + d; });
  const StrokeTween tween(a, b);
  const TracedInbetween in = tween.traced(0.3);
  EXPECT_LT(largest_gap(tween.at(0.3), in.graph, [](cv::Point2d p) { return p; }), 1e-12);
  ASSERT_EQ(in.origins.size(), in.graph.strokes.size());
  for (std::size_t s = 0; s < in.origins.size(); ++s) {
    const auto& points = in.graph.strokes[s].points;
    const StrokeOrigin& o = in.origins[s];
    ASSERT_EQ(o.in_a.size(), points.size());
    ASSERT_EQ(o.in_b.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_LT(cv::norm(o.in_a[i].position - (points[i].position - 0.3 * d)), 1e-9);
      EXPECT_LT(cv::norm(o.in_b[i].position - (points[i].position + 0.7 * d)), 1e-9);
      EXPECT_DOUBLE_EQ(o.in_a[i].thickness, points[i].thickness);
    }
  }
}

TEST(StrokeTween, IdenticalKeysGiveTheKeyAtEveryTime) {
  const StrokeGraph a = shapes::drawing([](cv::Point2d p) { return p; });
  const StrokeTween tween(a, a);
  for (const double t : {0.0, 0.4, 1.0}) EXPECT_LT(largest_gap(tween.at(0), tween.at(t), [](cv::Point2d p) { return p; }), 1e-9);
  // and at t = 0 the strokes are the smooth versions of the key's own: within a pixel of them
  const StrokeGraph start = tween.at(0);
  for (const auto& s : start.strokes) {
    const Polyline key = stroke_polyline(a.stroke(s.id));
    for (const auto& v : s.points) {
      double nearest = 1e9;
      for (std::size_t i = 0; i + 1 < key.size(); ++i) {
        const cv::Point2d e = key[i + 1] - key[i];
        const double u = std::clamp((v.position - key[i]).dot(e) / e.dot(e), 0.0, 1.0);
        nearest = std::min(nearest, cv::norm(v.position - (key[i] + u * e)));
      }
      EXPECT_LT(nearest, 1.0);
    }
  }
}

TEST(TangentWarp, KeepsTheEndsAndSetsTheEndTangents) {
  Polyline curve;
  for (int i = 0; i <= 1000; ++i) curve.push_back({i * 0.1, 10 * std::sin(i * 0.004)});
  const double start = direction(curve[0], curve[1]) + 0.4, end = direction(curve[999], curve[1000]) - 0.3;
  const Polyline warped = tangent_warp(curve, start, end);
  EXPECT_LT(cv::norm(warped.front() - curve.front()), 1e-12);
  EXPECT_LT(cv::norm(warped.back() - curve.back()), 1e-12);
  // Exact in the limit of fine sampling: the first edge errs by about b pi^2 e / 4L (0.0007 here).
  EXPECT_NEAR(angle_difference(direction(warped[0], warped[1]), start), 0.0, 1e-3);
  EXPECT_NEAR(angle_difference(direction(warped[999], warped[1000]), end), 0.0, 1e-3);
}

}  // namespace
}  // namespace celkit::tween
