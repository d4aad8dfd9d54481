// BetweenIT Sec. 3.2's correspondence tracing: copies match stroke for stroke, a stroke drawn the
// other way is matched reversed, and a stroke with no counterpart stays unmatched.
#include <celkit/tween/correspondence_tracing.h>

#include <algorithm>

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
  }
}

}  // namespace
}  // namespace celkit::tween
