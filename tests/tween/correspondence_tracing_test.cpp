// BetweenIT Sec. 3.2's correspondence tracing: copies match stroke for stroke, a stroke drawn the
// other way is matched reversed, a stroke with no counterpart stays unmatched (and costs half the
// threshold), and no global motion is taken that shrinks the drawing to a quarter or turns it over.
#include <celkit/tween/correspondence_tracing.h>

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <celkit/core/image_io.h>
#include <celkit/vectorize/vectorizer.h>
#include "support/test_support.h"
#include "tween/drawings.h"

namespace celkit::tween {
namespace {

StrokeGraph still() {
  return shapes::drawing([](cv::Point2d p) { return p; });
}

TEST(CorrespondenceTracing, TwoCopiesOfARealGraphMatchEveryStroke) {
  const StrokeGraph g = vectorize::vectorize_image(read_image(test::data_dir() / "kid/lineart/frame_0000.png"));
  const StrokeMatching matching(g, g);
  EXPECT_EQ(matching.matches().size(), g.strokes.size());
  for (const auto& m : matching.matches()) EXPECT_EQ(m.a, m.b);
}

TEST(CorrespondenceTracing, AShiftedCopyMatchesStrokeForStrokeWithoutError) {
  const StrokeGraph a = still(), b = shapes::drawing([](cv::Point2d p) { return p + cv::Point2d(12, -7); });
  const StrokeMatching matching(a, b);
  ASSERT_EQ(matching.matches().size(), a.strokes.size());
  for (const auto& m : matching.matches()) {
    EXPECT_EQ(m.a, m.b);
    EXPECT_FALSE(m.reversed);
  }
  EXPECT_NEAR(matching.global_motion()(0, 2), 12.0, 1e-6);
  EXPECT_NEAR(matching.global_motion()(1, 2), -7.0, 1e-6);
}

TEST(CorrespondenceTracing, AStrokeDrawnTheOtherWayIsMatchedReversed) {
  const StrokeGraph a = still();
  StrokeGraph b = a;
  Stroke& s = b.strokes[1];
  std::reverse(s.points.begin(), s.points.end());
  std::swap(s.from, s.to);
  b.order_strokes_ccw();
  const StrokeMatching matching(a, b);
  ASSERT_EQ(matching.matches().size(), a.strokes.size());
  for (const auto& m : matching.matches()) EXPECT_EQ(m.reversed, m.a == 1) << "stroke " << m.a;
}

TEST(CorrespondenceTracing, AStrokeWithoutACounterpartStaysUnmatched) {
  const StrokeGraph a = still();
  StrokeGraph b = a;  // without stroke 2 and its free end
  std::erase_if(b.strokes, [](const Stroke& s) { return s.id == 2; });
  std::erase_if(b.nodes, [&](const StrokeNode& n) { return n.id == a.stroke(2).to; });
  b.order_strokes_ccw();
  const StrokeMatching matching(a, b);
  EXPECT_FALSE(matching.match_of_a(2).has_value());
  for (int id : {0, 1, 3}) {
    ASSERT_TRUE(matching.match_of_a(id).has_value()) << "stroke " << id;
    EXPECT_EQ(matching.match_of_a(id)->b, id);
    EXPECT_NEAR(matching.match_of_a(id)->error, 0.0, 1e-9);  // the same stroke, in the same place
  }
  // The matching's cost: its errors (none) and half the threshold for the one stroke left over.
  EXPECT_NEAR(matching.cost(), 0.5 * kSimilarityThreshold, 1e-9);
}

TEST(CorrespondenceTracing, AMatchingThatSharesAnothersTableOfSimilaritiesMatchesAsIfItHadItsOwn) {
  // The skeleton's guided rounds and per-bone matchings reuse the first matching's table of E.
  const StrokeGraph a = still(), b = shapes::drawing([](cv::Point2d p) { return p + cv::Point2d(3, 2); });
  const StrokeMatching first(a, b);
  MatchingOptions fewer;
  fewer.removed_a = {1};
  const StrokeMatching own(a, b, fewer), shared(a, b, fewer, first.similarities());
  EXPECT_EQ(shared.similarities(), first.similarities());  // the same table, not a copy
  ASSERT_EQ(shared.matches().size(), own.matches().size());
  ASSERT_EQ(own.matches().size(), a.strokes.size() - 1);
  for (std::size_t k = 0; k < own.matches().size(); ++k) {
    EXPECT_EQ(shared.matches()[k].a, own.matches()[k].a);
    EXPECT_EQ(shared.matches()[k].b, own.matches()[k].b);
    EXPECT_DOUBLE_EQ(shared.matches()[k].error, own.matches()[k].error);
  }
}

// Four small strokes of unlike shapes (a line, an L, a V, a zigzag, each under 13 px long), each
// at `spread` times its offset from the canvas centre (the strokes keep their size), the whole
// then turned by `degrees` about the centre.
StrokeGraph marks(double spread, double degrees = 0) {
  const std::vector<std::vector<cv::Point2d>> shapes{{{0, 0}, {4, 0}, {8, 0}},
                                                      {{0, 0}, {5, 0}, {5, 5}},
                                                      {{0, 0}, {3, 4}, {6, 0}},
                                                      {{0, 0}, {3, 3}, {6, 0}, {9, 3}}};
  const std::vector<cv::Point2d> places{{-80, -80}, {80, -80}, {80, 80}, {-80, 80}};
  const double a = degrees * CV_PI / 180;
  const auto turn = [&](cv::Point2d d) {
    return cv::Point2d(200 + std::cos(a) * d.x - std::sin(a) * d.y, 200 + std::sin(a) * d.x + std::cos(a) * d.y);
  };
  StrokeGraph g;
  g.width = 400, g.height = 400;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    Stroke s;
    s.id = static_cast<int>(k), s.from = static_cast<int>(2 * k), s.to = static_cast<int>(2 * k + 1);
    for (const auto& p : shapes[k]) s.points.push_back({turn(spread * places[k] + p), 2.0});
    g.nodes.push_back({s.from, s.points.front().position, {}});
    g.nodes.push_back({s.to, s.points.back().position, {}});
    g.strokes.push_back(s);
  }
  g.order_strokes_ccw();
  return g;
}

TEST(CorrespondenceTracing, NoGlobalMotionThatShrinksTheDrawingToAQuarterOrTurnsItOver) {
  // Key B's four marks sit at a quarter of their distance from the centre in key A, as they are:
  // the similarity that carries A's marks onto B's within a few pixels shrinks the drawing to
  // 0.25, look-alikes agreeing, no motion of one drawing. The keys are taken as unmoved. Spread
  // to 1.25 instead, the drawing grows by 1.25, as a shot may: that motion is found. Turned by
  // 30 degrees it is found; turned upside down it is not (a limit: a half turn is what symmetric
  // strokes matched the other way agree on).
  EXPECT_FALSE(StrokeMatching(marks(1.0), marks(0.25)).global_motion_found());
  const StrokeMatching wider(marks(1.0), marks(1.25));
  ASSERT_TRUE(wider.global_motion_found());
  EXPECT_NEAR(std::hypot(wider.global_motion()(0, 0), wider.global_motion()(1, 0)), 1.25, 0.05);
  const StrokeMatching turned(marks(1.0), marks(1.0, 30));
  ASSERT_TRUE(turned.global_motion_found());
  EXPECT_NEAR(std::atan2(turned.global_motion()(1, 0), turned.global_motion()(0, 0)) * 180 / CV_PI, 30, 1.0);
  EXPECT_FALSE(StrokeMatching(marks(1.0), marks(1.0, 180)).global_motion_found());
}

}  // namespace
}  // namespace celkit::tween
