// Temporal noise control on the kid's boiling line art (data/kid/sketchy, 15 of its frames),
// scored as `celkit eval calm` scores it, against the clean frames it was made from.
#include <celkit/pipeline/evaluate_calm.h>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace celkit::pipeline {
namespace {

TEST(KidSketchy, NoiseFallsWithTheReductionAndAt100PercentFidelityBeatsTheInputAveragingAndTheMedian) {
  const auto dir = test::data_dir() / "kid" / "sketchy";
  std::vector<std::filesystem::path> frames;
  for (int i = 0; i < 15; ++i) frames.push_back(dir / "frames" / ("frame_00" + std::string(i < 10 ? "0" : "") + std::to_string(i) + ".png"));
  const CalmComparison c = compare_calm(frames, dir / "truth");
  ASSERT_EQ(c.frames, 15u);
  std::vector<CalmScore> celkit;
  for (const CalmScore& s : c.scores)
    if (s.method == "celkit") celkit.push_back(s);
  ASSERT_EQ(celkit.size(), 5u);
  const CalmScore& input = c.scores.front();
  const CalmScore& averaging = c.scores[c.scores.size() - 2];
  ASSERT_EQ(averaging.method, "neighbourhood averaging");
  for (std::size_t k = 1; k < celkit.size(); ++k) EXPECT_LT(celkit[k].noise, celkit[k - 1].noise) << k;
  // Measured: input noise 3.65, fidelity 2.53; celkit's noise 4.02 at 0 % (the input redrawn),
  // 2.89, 1.83, 0.95 and 0.30 at 100 %, its fidelity 2.85 at 0 % and 1.21 at 100 %;
  // neighbourhood averaging 1.75 and 2.04; the temporal median 0.26 and 1.34 (on these 15 frames
  // its window is clipped at both ends for a fifth of them; on all 61 its noise is 0.40). The
  // representative frames centred on their boil gave most of the fidelity (without it, 100 % was
  // 0.44 and 2.79 before the faint hatching was traced); the hatching, traced and drawn as light
  // as it is, 1.86 -> 1.21.
  const CalmScore& median = c.scores.back();
  ASSERT_EQ(median.method.rfind("temporal median", 0), 0u);
  EXPECT_LT(celkit.back().noise, 0.12 * input.noise);
  EXPECT_LT(celkit.back().noise, 1.5 * c.truth_noise + 0.3);  // the bound, 0.38 here
  EXPECT_LT(celkit.back().fidelity, input.fidelity - 0.2);
  EXPECT_LT(celkit.back().noise, 0.5 * averaging.noise);
  EXPECT_LT(celkit.back().fidelity, averaging.fidelity - 0.2);
  EXPECT_LT(celkit.back().fidelity, median.fidelity - 0.05);
  EXPECT_LT(c.truth_noise, 0.1);
}

}  // namespace
}  // namespace celkit::pipeline
