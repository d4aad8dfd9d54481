// Kort's matcher on real keys: its correspondence against the kid's true stroke labels, beside
// correspondence tracing in the same run, and its Coons inbetweens against held-out drawings.
// Figures in the comments were measured; the bounds leave a small tolerance.
#include <gtest/gtest.h>

#include <celkit/pipeline/evaluate_match.h>
#include <celkit/pipeline/evaluate_tween.h>

#include "support/test_support.h"

namespace celkit::pipeline {
namespace {

std::filesystem::path data(const std::string& rest) { return test::data_dir() / rest; }

MatchComparison kid_match(const std::string& a, const std::string& b) {
  return compare_matchers(data("kid/lineart/frame_" + a + ".png"), data("kid/lineart/frame_" + b + ".png"),
                          data("kid/stroke_labels/frame_" + a + ".png"), data("kid/stroke_labels/frame_" + b + ".png"));
}

TEST(KortQuality, KidKeysMatchAgainstTheTrueStrokeLabels) {
  const MatchComparison c = kid_match("0000", "0060");
  ASSERT_EQ(c.matchers.size(), 3u);
  const MatcherScore &kort = c.matchers[0], &cta = c.matchers[1];
  EXPECT_GT(kort.precision, 0.92);  // measured 0.949 (332 of 350 matched strokes right)
  EXPECT_GT(kort.recall, 0.84);     // 0.871 (0.909 before the faint hatching was traced); proximity: 0.845
  EXPECT_GE(kort.recall, cta.recall);
  EXPECT_GT(cta.precision, 0.95);   // 0.967
  // The Metropolis assignment keeps every rule; the Hungarian algorithm, exact on the rules of
  // one assignment, is its lower bound, and they come within 1 %.
  EXPECT_LE(c.kort.hungarian_cost, c.kort.metropolis_cost + 1e-9);
  EXPECT_LT(c.kort.metropolis_cost, 1.01 * c.kort.hungarian_cost);
}

TEST(KortQuality, KidMiddleKeyToTheLast) {
  const MatchComparison c = kid_match("0030", "0060");
  // Measured 0.939 and 0.929; correspondence tracing 0.986 and 0.937, three strokes more of 381:
  // on this near-still pair the two are level, within 1 % (before the faint hatching was traced,
  // 0.954 and 0.945 against 1.000 and 0.951 of 348).
  EXPECT_GT(c.matchers[0].precision, 0.92);
  EXPECT_GT(c.matchers[0].recall, 0.92);
  EXPECT_GE(c.matchers[0].recall, c.matchers[1].recall - 0.01);
}

TEST(KortQuality, KidFirstKeyToTheMiddle) {
  // Where Kort's recall stays below correspondence tracing's (0.898): the head turns further
  // than the kid's 1 % unit of translation lets a chain move.
  const MatchComparison c = kid_match("0000", "0030");
  EXPECT_GT(c.matchers[0].precision, 0.92);  // measured 0.942
  EXPECT_GT(c.matchers[0].recall, 0.83);     // 0.858
}

TEST(KortQuality, JostcHandThatTurnsBeatsLinearAndTheNearestKey) {
  // A pair of large motion, where holding a key beats BetweenIT's every trajectory.
  const TweenComparison c = compare_tween(data("jostc/clean/raster/2-0.png"), data("jostc/clean/raster/2-2.png"),
                                          data("jostc/clean/raster/2-1.png"), 0.5);
  ASSERT_TRUE(c.kort_coons.has_value());
  EXPECT_LT(*c.kort_coons, 44.5);       // measured 41.83 (its own linear paths: 44.94)
  EXPECT_LT(*c.kort_coons, c.nearest);  // 49.30
  EXPECT_LT(*c.kort_coons, c.linear);   // BetweenIT's correspondence on straight lines: 55.71
}

TEST(KortQuality, JostcCarThatSquashesBeatsLinearAndTheNearestKey) {
  // The car squashes and stretches as it jumps. Frames that carry the drawing's stretch
  // (chain_graph.h) and a translation unit of the shot's own motion (shot_motion.h, 7.9 % of
  // the diagonal here) let 22 of its 25 chains find partners.
  const TweenComparison c = compare_tween(data("jostc/clean/raster/4-0.png"), data("jostc/clean/raster/4-2.png"),
                                          data("jostc/clean/raster/4-1.png"), 0.5);
  ASSERT_TRUE(c.kort_coons.has_value());
  EXPECT_LT(*c.kort_coons, 55.0);       // measured 51.57
  EXPECT_LT(*c.kort_coons, c.nearest);  // 82.84
  EXPECT_LT(*c.kort_coons, c.linear);   // BetweenIT's correspondence on straight lines: 59.83
}

}  // namespace
}  // namespace celkit::pipeline
