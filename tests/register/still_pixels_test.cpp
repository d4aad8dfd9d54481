// Keeping the keys where nothing moved, on exact cases: an edge that both keys share comes back
// exactly from an inbetween that moved it; an edge that moved by under a pixel where the
// registration says so becomes the keys' cross-dissolve, and one that moved 3 px does not; a
// hand that moves keeps its inbetween wherever it passes, over a background or a coat that both
// keys show alike; the ramp into a still region.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/register/still_pixels.h>

namespace celkit::registration {
namespace {

const cv::Size kFrame(120, 80);
const cv::Scalar kCoat(0.2, 0.4, 0.6, 1), kHand(0.9, 0.7, 0.5, 1);

// A coat over the left half (premultiplied, opaque) with a soft edge at x = edge.
cv::Mat coat(double edge) {
  cv::Mat m(kFrame, CV_32FC4, cv::Scalar::all(0));
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const double cover = std::clamp(edge - x, 0.0, 1.0);  // pixel [x, x + 1) covered left of edge
      m.at<cv::Vec4f>(y, x) = cv::Vec4f(kCoat[0], kCoat[1], kCoat[2], 1) * static_cast<float>(cover);
    }
  return m;
}

cv::Mat with_hand(cv::Mat image, cv::Rect hand) {
  image(hand).setTo(kHand);
  return image;
}

double max_difference(const cv::Mat& a, const cv::Mat& b, cv::Rect where) {
  cv::Mat d;
  cv::absdiff(a(where), b(where), d);
  double worst = 0;
  cv::minMaxLoc(d.reshape(1), nullptr, &worst);
  return worst;
}

TEST(StillPixels, AnEdgeBothKeysShareComesBackExactlyFromAnInbetweenThatMovedIt) {
  const cv::Mat key = coat(50.5);
  cv::Mat inbetween = coat(50.8);  // the rebuild put the edge 0.3 px off
  ASSERT_GT(max_difference(inbetween, key, {0, 0, kFrame.width, kFrame.height}), 0.29);
  keep_still_pixels(still_pixels(key, key), 0.5, inbetween);
  EXPECT_EQ(max_difference(inbetween, key, {0, 0, kFrame.width, kFrame.height}), 0);  // identical keys: all still
}

TEST(StillPixels, AnEdgeThatMovedUnderAPixelWhereTheRegistrationSaysSoIsTheKeysCrossDissolve) {
  const cv::Mat a = coat(50.5), b = coat(51.1), slow(kFrame, CV_8U, cv::Scalar(1));
  const cv::Rect edge(48, 0, 6, kFrame.height);
  cv::Mat dissolve;
  cv::addWeighted(a, 0.75, b, 0.25, 0, dissolve);
  const cv::Mat rebuilt = coat(50.9);  // the rebuild's edge at t = 0.25, 0.25 px off
  cv::Mat with_field = rebuilt.clone(), without = rebuilt.clone();
  keep_still_pixels(still_pixels(a, b, slow), 0.25, with_field);
  EXPECT_LT(max_difference(with_field, dissolve, edge), 1e-6);
  keep_still_pixels(still_pixels(a, b), 0.25, without);  // no field: only agreeing keys are still
  EXPECT_LT(max_difference(without, rebuilt, edge), 1e-6);
  // An edge that moved 3 px lies outside the other key's range: the inbetween stays.
  cv::Mat far = coat(52);
  keep_still_pixels(still_pixels(a, coat(53.5), slow), 0.5, far);
  EXPECT_LT(max_difference(far, coat(52), edge), 1e-6);
}

TEST(StillPixels, AHandThatMovesKeepsItsInbetweenWhereverItPasses) {
  // The hand moves from x 10 to x 70 over the coat (x < 50.5) and the background; at t = 0.5 it
  // is at x 40, over pixels that show coat and background alike in both keys.
  const cv::Rect in_a(10, 30, 20, 20), at_t(40, 30, 20, 20), in_b(70, 30, 20, 20);
  const cv::Mat a = with_hand(coat(50.5), in_a), b = with_hand(coat(50.5), in_b);
  const cv::Mat exact = with_hand(coat(50.5), at_t);
  cv::Mat inbetween = with_hand(coat(50.8), at_t);  // the hand right, the coat's edge 0.3 px off
  const StillPixels still = still_pixels(a, b);
  const cv::Mat weight = still_weight(still, inbetween);
  EXPECT_EQ(cv::countNonZero(weight(at_t)), 0);  // nothing of the hand is taken for still
  keep_still_pixels(still, 0.5, inbetween);
  EXPECT_EQ(max_difference(inbetween, exact, at_t), 0);
  // Away from the hand's three places (by the ramp), the coat's edge is the keys' again.
  EXPECT_EQ(max_difference(inbetween, exact, {45, 0, 15, 26}), 0);
  EXPECT_EQ(max_difference(inbetween, exact, {45, 54, 15, 26}), 0);
}

TEST(StillPixels, TheKeysWeightRisesOverTheRampFromWhereTheyDiffer) {
  cv::Mat a(kFrame, CV_32FC4, cv::Scalar::all(0)), b = a.clone();
  b.at<cv::Vec4f>(40, 60) = {1, 1, 1, 1};  // the keys differ at one pixel
  const cv::Mat weight = still_weight(still_pixels(a, b), a);
  EXPECT_FLOAT_EQ(weight.at<float>(40, 60), 0);
  EXPECT_NEAR(weight.at<float>(40, 61), 1 / kStillRampPx, 1e-4);
  EXPECT_NEAR(weight.at<float>(40, 62), 2 / kStillRampPx, 1e-4);
  EXPECT_FLOAT_EQ(weight.at<float>(40, 63), 1);
  EXPECT_FLOAT_EQ(weight.at<float>(0, 0), 1);
}

TEST(StillPixels, ScansThatDifferByTheirGrainHaveNothingStill) {
  cv::Mat a(kFrame, CV_32FC4), b(kFrame, CV_32FC4);
  cv::RNG rng(7);
  rng.fill(a, cv::RNG::UNIFORM, 0.4, 0.6);
  b = a + cv::Scalar::all(2 * kStillTolerance);  // the same picture, another exposure
  EXPECT_EQ(cv::countNonZero(still_weight(still_pixels(a, b), a)), 0);
}

TEST(StillPixels, KeysOrAnInbetweenOfAnotherKindAreRefused) {
  const cv::Mat a(kFrame, CV_32FC4, cv::Scalar::all(0)), grey(kFrame, CV_32F, cv::Scalar(0));
  EXPECT_THROW(still_pixels(a, grey), NumericError);
  EXPECT_THROW(still_pixels(a, cv::Mat(cv::Size(10, 10), CV_32FC4, cv::Scalar::all(0))), NumericError);
  cv::Mat small(cv::Size(10, 10), CV_32FC4, cv::Scalar::all(0));
  EXPECT_THROW(keep_still_pixels(still_pixels(a, a), 0.5, small), NumericError);
  EXPECT_THROW(still_pixels(a, a, cv::Mat(cv::Size(10, 10), CV_8U, cv::Scalar(1))), NumericError);
}

}  // namespace
}  // namespace celkit::registration
