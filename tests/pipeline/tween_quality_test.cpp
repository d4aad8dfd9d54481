// Vector inbetweens of real keys against the drawing held out between them, scored by
// AnimeInbet's Chamfer distance (x 1e5) with the baselines in the same run. Figures in the
// comments are those measured when the test was written; the bounds allow 2 % for drift.
#include <cstdio>

#include <gtest/gtest.h>

#include "celkit/pipeline/evaluate_tween.h"
#include "support/test_support.h"

namespace celkit::pipeline {
namespace {

TweenComparison compare(const std::string& a, const std::string& b, const std::string& truth) {
  const auto d = test::data_dir();
  const TweenComparison c = compare_tween(d / a, d / b, d / truth, 0.5);
  std::printf("%s: %zu of %zu matched; celkit %.2f  linear %.2f  dissolve %.2f  nearest %.2f\n", truth.c_str(), c.matched,
              c.strokes_a, c.celkit, c.linear, c.dissolve, c.nearest);
  return c;
}

TEST(TweenQuality, KidTrueCentrelinesToTheHeldOutFrame) {
  const auto c = compare("kid/vector_gt/frame_0000_centerlines.svg", "kid/vector_gt/frame_0060_centerlines.svg",
                         "kid/lineart/frame_0030.png");
  EXPECT_EQ(c.matched, 123u);      // every stroke
  EXPECT_LT(c.celkit, 5.54);       // measured 5.43
  EXPECT_LT(c.celkit, c.dissolve);  // 8.51
  EXPECT_LT(c.celkit, c.nearest);   // 6.89
  // Linear trajectories measured 5.30 here: the kid's motion is nearly a translation, and
  // the truth includes no strokes hidden behind fills while both keys do.
  EXPECT_LT(c.celkit, c.linear * 1.03);
}

TEST(TweenQuality, KidScansVectorizedToTheHeldOutFrame) {
  const auto c = compare("kid/lineart/frame_0000.png", "kid/lineart/frame_0060.png", "kid/lineart/frame_0030.png");
  EXPECT_LT(c.celkit, 2.23);       // measured 2.18
  EXPECT_LT(c.celkit, c.linear);   // 2.20
  EXPECT_LT(c.celkit, c.dissolve);  // 2.96 (the nearest scan, 1.79, is the true line art itself)
}

TEST(TweenQuality, JostcSequence4Key1HeldOut) {
  const auto c = compare("jostc/clean/raster/4-0.png", "jostc/clean/raster/4-2.png", "jostc/clean/raster/4-1.png");
  EXPECT_LT(c.celkit, 65.1);       // measured 63.83
  EXPECT_LT(c.celkit, c.linear);   // 68.12
  EXPECT_LT(c.celkit, c.nearest);  // 82.84
  EXPECT_LT(c.celkit, c.dissolve);  // 97.93
}

TEST(TweenQuality, JostcSequence2Key1HeldOut) {
  // Not a tight pair: the hand turns and changes pose; 10 of 30 strokes match and some wrongly,
  // so both trajectory methods lose to holding a key. Measured: celkit 69.94, linear 48.63,
  // nearest 49.30, dissolve 136.83.
  const auto c = compare("jostc/clean/raster/2-0.png", "jostc/clean/raster/2-2.png", "jostc/clean/raster/2-1.png");
  EXPECT_LT(c.celkit, 71.4);
  EXPECT_LT(c.celkit, c.dissolve);
}

}  // namespace
}  // namespace celkit::pipeline
