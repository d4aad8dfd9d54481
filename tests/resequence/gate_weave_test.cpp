// Gate weave on cases with exact answers: a disc moved by a known step, and frames on a known
// motion with a jitter that leaves their least-squares line where the motion is.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/resequence/gate_weave.h>

namespace celkit::resequence {
namespace {

cv::Mat disc(cv::Point centre) {
  cv::Mat m(cv::Size(300, 200), CV_8U, cv::Scalar(0));
  cv::circle(m, centre, 40, 255, cv::FILLED);
  return m;
}

TEST(GateWeave, TheSilhouettesOffsetIsTheMoveOfADisc) {
  const cv::Point2d d = silhouette_offset(disc({150, 100}), disc({153, 98}));
  EXPECT_NEAR(d.x, 3, 0.1);
  EXPECT_NEAR(d.y, -2, 0.1);
  EXPECT_EQ(silhouette_offset(disc({150, 100}), cv::Mat::zeros(200, 300, CV_8U)), cv::Point2d(0, 0));
}

// Frames 0..3 and 7..10 around a hole at 4..6, on the motion (0.5 j, -0.25 j). The jitter
// (+1, -1, -1, +1, +1, -1, -1, +1) per axis sums to 0 and to 0 against j, so the frames'
// least-squares line is the motion itself, and the frames a = 3 and b = 7 are both off it by +1.
std::vector<FramePosition> jittered(double amplitude_x, double amplitude_y) {
  const int frames[] = {0, 1, 2, 3, 7, 8, 9, 10};
  const double jitter[] = {1, -1, -1, 1, 1, -1, -1, 1};
  std::vector<FramePosition> out;
  for (int i = 0; i < 8; ++i)
    out.push_back({frames[i], {0.5 * frames[i] + amplitude_x * jitter[i], -0.25 * frames[i] + amplitude_y * jitter[i]}});
  return out;
}

TEST(GateWeave, ARemadeFrameIsMovedOffItsKeysJitterOntoTheMotion) {
  const WeaveEstimate e = weave_correction(jittered(1, -2), 3, 7, 5);
  EXPECT_NEAR(e.shift.x, -1, 1e-9);  // the blend of a and b is off by (+1, -2); the line is not
  EXPECT_NEAR(e.shift.y, 2, 1e-9);
  EXPECT_GT(e.weave_px, kMinWeavePx);
  // Nearer a, the blend holds more of a's jitter; a and b's are the same here, so the same move.
  EXPECT_NEAR(weave_correction(jittered(1, -2), 3, 7, 4).shift.x, -1, 1e-9);
}

TEST(GateWeave, AFrameFarOffTheLineIsLeftOut) {
  std::vector<FramePosition> around = jittered(1, -2);
  around.push_back({12, {0.5 * 12 + 30, -0.25 * 12}});  // a frame segmented in part: 30 px off
  const WeaveEstimate e = weave_correction(around, 3, 7, 5);
  EXPECT_NEAR(e.shift.x, -1, 1e-9);
  EXPECT_NEAR(e.shift.y, 2, 1e-9);
  // On clean frames, a frame 1.5 px off is an outlier too, and no weave is left to remove.
  std::vector<FramePosition> clean;
  for (int j : {0, 1, 2, 3, 7, 8, 9, 10}) clean.push_back({j, {0.5 * j, 0.0}});
  clean[1].position.x += 1.5;
  EXPECT_EQ(weave_correction(clean, 3, 7, 5).shift, cv::Point2d(0, 0));
}

TEST(GateWeave, ACurvedMotionWithoutJitterIsLeftWhereTheBlendPutsIt) {
  std::vector<FramePosition> curved;
  for (int j : {0, 1, 2, 3, 7, 8, 9, 10}) curved.push_back({j, {0.2 * j * j, 3.0 * j}});
  const WeaveEstimate e = weave_correction(curved, 3, 7, 5);
  EXPECT_LT(e.weave_px, 1e-9);  // a quadratic explains it all: no weave
  EXPECT_EQ(e.shift, cv::Point2d(0, 0));
  // So is a jitter too small to be told from what the measurement resolves.
  EXPECT_EQ(weave_correction(jittered(0.05, 0.05), 3, 7, 5).shift, cv::Point2d(0, 0));
}

// Frames 0..60 around a hole at 28..32 on the motion `at`, each jittered by a whole pixel or two
// on each axis as the kid's scans are (uniform in -2..2, a fixed seed).
template <class Motion>
std::vector<FramePosition> weaving(Motion at, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> jitter(-2, 2);
  std::vector<FramePosition> out;
  for (int j = 0; j <= 60; ++j) {
    const cv::Point2d weave(jitter(random), jitter(random));
    if (j < 28 || j > 32) out.push_back({j, at(j) + weave});
  }
  return out;
}

cv::Point2d place_of(const std::vector<FramePosition>& frames, int frame) {
  for (const FramePosition& f : frames)
    if (f.frame == frame) return f.position;
  return {};
}

// How far the remade frame at 30 lands from the motion: the blend of frames 27 and 33 moved by
// the shift, against the motion at 30.
template <class Motion>
double landing_error(const std::vector<FramePosition>& frames, Motion at, const WeaveEstimate& e) {
  return cv::norm(0.5 * (place_of(frames, 27) + place_of(frames, 33)) + e.shift - at(30));
}

// The four good frames on each side of the hole at 28..32 alone.
std::vector<FramePosition> nearest_four(const std::vector<FramePosition>& frames) {
  std::vector<FramePosition> four;
  for (const FramePosition& f : frames)
    if (std::abs(f.frame - 30) <= 6) four.push_back(f);
  return four;
}

TEST(GateWeave, ASlowMotionTakesMoreFramesAndAveragesMoreOfTheirJitterOut) {
  const auto slow = [](int j) { return cv::Point2d(0.05 * j, -0.03 * j); };
  double near_only = 0, widened = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const std::vector<FramePosition> frames = weaving(slow, seed), four = nearest_four(frames);
    const WeaveEstimate e = weave_correction(frames, 27, 33, 30);
    EXPECT_GT(e.frames, 8);
    near_only += landing_error(four, slow, weave_correction(four, 27, 33, 30)) / 20;
    widened += landing_error(frames, slow, e) / 20;
  }
  // Measured over the 20 seeds: 0.60 px off the motion with the four frames a side, 0.27 px with
  // the frames the rule takes.
  EXPECT_LT(widened, 0.6 * near_only);
}

TEST(GateWeave, AnAcceleratingMotionKeepsTheLineToTheFramesNearTheHole) {
  const auto fast = [](int j) { return cv::Point2d(0.1 * (j - 30) * (j - 30), 2.0 * j); };
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const std::vector<FramePosition> frames = weaving(fast, seed), four = nearest_four(frames);
    const WeaveEstimate e = weave_correction(frames, 27, 33, 30);
    // A line through every frame would miss the motion at 30 by about 0.1 times the mean of
    // (j - 30)^2 over them, some 30 px. The rule stops within a few frames of the four a side,
    // whose own chord is off by 0.1 * 21.5 = 2.2 px, and lands at most 0.8 px further off than
    // that chord does (measured over the five seeds: 10 to 12 frames, 1.9 to 3.9 px off).
    EXPECT_LT(e.frames, 14);
    EXPECT_LT(landing_error(frames, fast, e), landing_error(four, fast, weave_correction(four, 27, 33, 30)) + 1.5);
  }
}

TEST(GateWeave, TooFewFramesOrKeysNotAmongThemGiveNoMoveAndARepeatedFrameIsRefused) {
  std::vector<FramePosition> three = {{0, {1, 0}}, {3, {-1, 0}}, {7, {1, 0}}};
  EXPECT_EQ(weave_correction(three, 3, 7, 5).shift, cv::Point2d(0, 0));
  EXPECT_EQ(weave_correction(jittered(1, 1), 4, 7, 5).shift, cv::Point2d(0, 0));
  std::vector<FramePosition> twice = jittered(1, 1);
  twice.push_back(twice.front());
  EXPECT_THROW(weave_correction(twice, 3, 7, 5), InputError);
}

}  // namespace
}  // namespace celkit::resequence
