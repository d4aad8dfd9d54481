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

MatchComparison kid_match(const std::string& a, const std::string& b, std::uint64_t seed = 1) {
  kort::KortOptions o;
  o.seed = seed;
  return compare_matchers(data("kid/lineart/frame_" + a + ".png"), data("kid/lineart/frame_" + b + ".png"),
                          data("kid/stroke_labels/frame_" + a + ".png"), data("kid/stroke_labels/frame_" + b + ".png"), o);
}

// Kort's assignment is a Metropolis search: on the kid's keys its recall moves by up to 0.05
// from one seed to the next, more than most changes to the graphs it matches do. The kid tests
// take its mean over seeds 1 to 4; correspondence tracing is deterministic.
struct SeedMean {
  MatchComparison first;  // seed 1
  double precision = 0, recall = 0;
};
SeedMean kid_match_seeds(const std::string& a, const std::string& b) {
  SeedMean m;
  constexpr int kSeeds = 4;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const MatchComparison c = kid_match(a, b, static_cast<std::uint64_t>(seed));
    if (seed == 1) m.first = c;
    m.precision += c.matchers[0].precision / kSeeds, m.recall += c.matchers[0].recall / kSeeds;
  }
  return m;
}

TEST(KortQuality, KidKeysMatchAgainstTheTrueStrokeLabels) {
  const SeedMean m = kid_match_seeds("0000", "0060");
  const MatchComparison& c = m.first;
  ASSERT_EQ(c.matchers.size(), 3u);
  const MatcherScore& cta = c.matchers[1];
  // Measured 0.908 and 0.871 (seeds 1-4: recall 0.875, 0.877, 0.857, 0.877); correspondence
  // tracing 0.931 and 0.885. The faint marks (the hatching) hold the misses: of the 104 strokes
  // under 1 px wide, seed 1 matches 0.758 right, and of the 295 lines 0.961 (recall 0.929; tracing
  // 0.982, 0.936). A hatch matched to its neighbour in the grid is a miss against the labels.
  EXPECT_GT(m.precision, 0.89);
  EXPECT_GT(m.recall, 0.85);
  EXPECT_GT(m.recall, cta.recall - 0.03);  // level with correspondence tracing, within 3 %
  EXPECT_GT(cta.precision, 0.91);
  // The Metropolis assignment keeps every rule; the Hungarian algorithm, exact on the rules of
  // one assignment, is its lower bound, and they come within 1 %.
  EXPECT_LE(c.kort.hungarian_cost, c.kort.metropolis_cost + 1e-9);
  EXPECT_LT(c.kort.metropolis_cost, 1.01 * c.kort.hungarian_cost);
}

TEST(KortQuality, KidMiddleKeyToTheLast) {
  const SeedMean m = kid_match_seeds("0030", "0060");
  // Measured 0.947 and 0.930 (seeds 1-4: 0.939, 0.934, 0.924, 0.924); correspondence tracing
  // 0.964 and 0.924: on this near-still pair the two are level, within 1 %.
  EXPECT_GT(m.precision, 0.92);
  EXPECT_GT(m.recall, 0.91);
  EXPECT_GE(m.recall, m.first.matchers[1].recall - 0.01);
}

TEST(KortQuality, KidFirstKeyToTheMiddle) {
  // Where Kort's recall stays below correspondence tracing's (0.882): the head turns further
  // than the kid's 1 % unit of translation lets a chain move.
  const SeedMean m = kid_match_seeds("0000", "0030");
  EXPECT_GT(m.precision, 0.90);  // measured 0.921
  EXPECT_GT(m.recall, 0.82);     // 0.847 (seeds 1-4: 0.864, 0.837, 0.849, 0.837)
}

TEST(KortQuality, JostcHandThatTurnsBeatsLinearAndTheNearestKey) {
  // A pair of large motion, where holding a key beats BetweenIT's every trajectory. On it Kort's
  // Coons inbetween moves by a third from one seed to the next (seeds 1-4: 45.15, 36.36, 54.26,
  // 34.29), and by as much when a speck of the keys changes: the test takes their mean, as the
  // kid's take their recall's.
  constexpr int kSeeds = 4;
  double coons = 0;
  TweenComparison c;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    TweenMethods methods;
    methods.seed = static_cast<std::uint64_t>(seed);
    c = compare_tween(data("jostc/clean/raster/2-0.png"), data("jostc/clean/raster/2-2.png"), data("jostc/clean/raster/2-1.png"),
                      0.5, {}, {}, {}, methods);
    ASSERT_TRUE(c.kort_coons.has_value());
    coons += *c.kort_coons / kSeeds;
  }
  EXPECT_LT(coons, 46.0);        // measured 42.52
  EXPECT_LT(coons, c.nearest);   // 49.30
  EXPECT_LT(coons, c.linear);    // BetweenIT's correspondence on straight lines: 120.70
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
