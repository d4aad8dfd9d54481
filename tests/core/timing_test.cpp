#include <celkit/core/timing.h>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <celkit/core/error.h>

namespace celkit {
namespace {

TEST(Timing, ListIsSortedAndDeduplicated) {
  EXPECT_EQ(parse_timing("0.75,0.25,0.5,0.25"), (std::vector<double>{0.25, 0.5, 0.75}));
}

TEST(Timing, EvenSpacing) {
  EXPECT_EQ(parse_timing("even:3"), (std::vector<double>{0.25, 0.5, 0.75}));
}

TEST(Timing, SlowInOutIsSymmetricAndDenserNearTheKeys) {
  const auto ts = parse_timing("slow-in-out:3");
  ASSERT_EQ(ts.size(), 3u);
  EXPECT_NEAR(ts[0], 0.5 * (1.0 - std::cos(std::numbers::pi / 4)), 1e-12);
  EXPECT_EQ(ts[1], 0.5);
  EXPECT_NEAR(ts[0] + ts[2], 1.0, 1e-12);
  EXPECT_LT(ts[0], 0.25);  // closer to key A than even spacing
}

TEST(Timing, BadChartsAreInputErrors) {
  for (const char* chart : {"", "0", "1", "0.5,", "1.5", "abc", "even:0", "even:x", "fast:3", "0.5,nan"}) {
    EXPECT_THROW(parse_timing(chart), InputError) << chart;
  }
}

}  // namespace
}  // namespace celkit
