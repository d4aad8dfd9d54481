// Strokes joined into drawn lines by good continuation, on junctions whose answer is known.
#include <celkit/vectorize/continuation.h>
#include <celkit/vectorize/vectorizer.h>

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>

#include "support/test_support.h"

namespace celkit::vectorize {
namespace {

// Strokes from a centre node at (50, 50) out to each point, `widths` px wide (2 if not given).
StrokeGraph star(const std::vector<cv::Point2d>& tips, const std::vector<double>& widths = {}) {
  StrokeGraph g;
  g.width = g.height = 100;
  g.nodes.push_back({0, {50, 50}, {}});
  for (std::size_t i = 0; i < tips.size(); ++i) {
    const int tip = static_cast<int>(i) + 1;
    g.nodes.push_back({tip, tips[i], {}});
    const double w = i < widths.size() ? widths[i] : 2.0;
    Stroke s{static_cast<int>(i), 0, tip, {}};
    for (double t = 0; t <= 1.0001; t += 0.1) s.points.push_back({(1 - t) * cv::Point2d(50, 50) + t * tips[i], w});
    g.strokes.push_back(std::move(s));
  }
  g.order_strokes_ccw();
  return g;
}

// The chains as sorted sets of stroke ids, sorted.
std::vector<std::vector<int>> lines(const std::vector<StrokeChain>& chains) {
  std::vector<std::vector<int>> out;
  for (const auto& c : chains) {
    std::vector<int> s = c.strokes;
    std::sort(s.begin(), s.end());
    out.push_back(s);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Continuation, AnXIsTwoLinesThroughItsJunction) {
  const StrokeGraph x = star({{10, 10}, {90, 10}, {90, 90}, {10, 90}});
  EXPECT_EQ(lines(chain_strokes(x)), (std::vector<std::vector<int>>{{0, 2}, {1, 3}}));
}

TEST(Continuation, ATEndsItsStemAndContinuesItsBar) {
  const StrokeGraph t = star({{10, 50}, {90, 50}, {50, 90}});
  EXPECT_EQ(lines(chain_strokes(t)), (std::vector<std::vector<int>>{{0, 1}, {2}}));
}

TEST(Continuation, AYWhoseArmsAllTurnSharplyIsThreeLines) {
  const StrokeGraph y = star({{50, 10}, {85, 70}, {15, 70}});
  EXPECT_EQ(chain_strokes(y).size(), 3u);
}

TEST(Continuation, ALineDoesNotContinueIntoOneThreeTimesItsWidth) {
  // The bar's right half is 6 px wide, its left 2 px: two lines meet there, not one.
  const StrokeGraph t = star({{10, 50}, {90, 50}, {50, 90}}, {2, 6, 2});
  EXPECT_EQ(chain_strokes(t).size(), 3u);
}

TEST(Continuation, ACornerBetweenTwoStrokesIsOneLine) {
  StrokeGraph v = star({{10, 50}, {50, 90}});  // a right angle: only two strokes meet
  const auto chains = chain_strokes(v);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(chains[0].strokes.size(), 2u);
}

TEST(Continuation, VectorizedCrossingKeepsEachLineWhole) {
  // Two 3 px lines crossing at 80 degrees, drawn and vectorized: two chains, each covering one
  // line end to end.
  cv::Mat ink = cv::Mat::zeros(200, 200, CV_8U);
  cv::line(ink, {20, 100}, {180, 100}, 255, 3);
  cv::line(ink, {86, 20}, {114, 180}, 255, 3);
  const StrokeGraph g = vectorize_ink(ink);
  ASSERT_EQ(g.chains.size(), 2u) << g.strokes.size() << " strokes";
  for (const StrokeChain& c : g.chains) {
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (int id : c.strokes)
      for (const auto& v : g.stroke(id).points)
        x0 = std::min(x0, v.position.x), x1 = std::max(x1, v.position.x), y0 = std::min(y0, v.position.y),
        y1 = std::max(y1, v.position.y);
    EXPECT_TRUE((x1 - x0 > 150 && y1 - y0 < 10) || (y1 - y0 > 150 && x1 - x0 < 40)) << x0 << " " << x1 << " " << y0 << " " << y1;
  }
}

TEST(Continuation, ChainsRoundTripThroughJsonAndAreValidated) {
  StrokeGraph x = star({{10, 10}, {90, 10}, {90, 90}, {10, 90}});
  x.chains = chain_strokes(x);
  const auto dir = test::scratch_dir("chains");
  write_stroke_graph(dir / "x.json", x);
  EXPECT_EQ(lines(read_stroke_graph(dir / "x.json").chains), lines(x.chains));
  x.chains.push_back({9, {0}});  // stroke 0 in two chains
  EXPECT_THROW(x.validate(), InputError);
  x.chains = {{0, {0, 42}}};  // an unknown stroke
  EXPECT_THROW(x.validate(), InputError);
}

}  // namespace
}  // namespace celkit::vectorize
