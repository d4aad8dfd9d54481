#include <celkit/segment/morphology.h>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace celkit::segment {
namespace {

cv::Mat blank() { return cv::Mat::zeros(100, 100, CV_8U); }
void box(cv::Mat& m, int x, int y, int w, int h, int value = 255) { m(cv::Rect(x, y, w, h)).setTo(value); }

TEST(Morphology, LargestRegionIsKeptAndSmallerOnesRemoved) {
  cv::Mat m = blank();
  box(m, 10, 10, 20, 20);  // 400 px
  box(m, 60, 60, 5, 5);    // 25 px
  MorphologyOptions options;
  options.largest_only = true;
  MorphologyReport report;
  const cv::Mat out = keep_regions(m, options, &report);
  EXPECT_EQ(cv::countNonZero(out), 400);
  EXPECT_EQ(report.regions, 2);
  EXPECT_EQ(report.regions_removed, 1);
  EXPECT_EQ(report.removed_area, 25);
  EXPECT_EQ(report.largest_removed_area, 25);
}

TEST(Morphology, RegionsAboveTheMinimumAreaStay) {
  cv::Mat m = blank();
  box(m, 10, 10, 20, 20);  // 400
  box(m, 60, 60, 10, 10);  // 100
  box(m, 80, 10, 3, 3);    // 9
  MorphologyOptions options;
  options.min_area = 100;
  EXPECT_EQ(cv::countNonZero(keep_regions(m, options)), 500);
}

TEST(Morphology, DefaultMinimumAreaScalesWithTheFrame) {
  // The paper's 10,000 px at 720x480 is 2.894 % of the frame.
  EXPECT_NEAR(min_region_area({}, 720.0 * 480.0), 10000.0, 1e-9);
  EXPECT_NEAR(min_region_area({}, 576.0 * 1008.0), 10000.0 * 576 * 1008 / (720 * 480), 1e-6);
}

TEST(Morphology, DiagonalNeighboursAreOneRegion) {
  cv::Mat m = blank();
  box(m, 10, 10, 5, 5);
  box(m, 15, 15, 5, 5);  // touches the first only at a corner: 8-connected
  MorphologyOptions options;
  options.largest_only = true;
  MorphologyReport report;
  EXPECT_EQ(cv::countNonZero(keep_regions(m, options, &report)), 50);
  EXPECT_EQ(report.regions, 1);
}

TEST(Morphology, EnclosedHolesAreFilled) {
  cv::Mat m = blank();
  box(m, 20, 20, 40, 40);
  box(m, 30, 30, 10, 10, 0);  // 100 px hole
  box(m, 45, 45, 3, 3, 0);    // 9 px hole
  MorphologyReport report;
  const cv::Mat out = fill_holes(m, {}, &report);
  EXPECT_EQ(cv::countNonZero(out), 1600);
  EXPECT_EQ(report.holes_filled, 2);
  EXPECT_EQ(report.filled_area, 109);
}

TEST(Morphology, LargeHolesCanBeKept) {
  cv::Mat m = blank();
  box(m, 20, 20, 40, 40);
  box(m, 30, 30, 10, 10, 0);  // 100 px: a hand making a circle
  box(m, 45, 45, 3, 3, 0);    // 9 px: a speck
  MorphologyOptions options;
  options.keep_holes_above = 50;
  MorphologyReport report;
  const cv::Mat out = fill_holes(m, options, &report);
  EXPECT_EQ(cv::countNonZero(out), 1600 - 100);
  EXPECT_EQ(report.holes_filled, 1);
  EXPECT_EQ(report.holes_kept, 1);
}

TEST(Morphology, BackgroundOpenToTheBorderIsNotAHole) {
  cv::Mat m = blank();
  box(m, 0, 20, 40, 40);
  box(m, 0, 30, 10, 10, 0);  // a bay reaching the left edge
  EXPECT_EQ(cv::countNonZero(fill_holes(m, {})), 1600 - 100);
}

TEST(Morphology, HoleLeakingOnlyDiagonallyIsStillAHole) {
  // Background is 4-connected: a pocket that meets the outside only at a corner is enclosed.
  cv::Mat m = blank();
  box(m, 20, 20, 20, 20);
  box(m, 25, 25, 10, 10, 0);
  m.at<std::uint8_t>(24, 24) = 0;  // diagonal link from the pocket's corner ...
  m.at<std::uint8_t>(23, 23) = 0;  // ... towards the outside,
  m.at<std::uint8_t>(22, 22) = 0;
  m.at<std::uint8_t>(21, 21) = 0;
  m.at<std::uint8_t>(20, 20) = 0;  // which reaches it only through corners
  EXPECT_EQ(cv::countNonZero(fill_holes(m, {})), 400 - 1);  // only the true outside corner stays
}

TEST(Morphology, EmptyMaskStaysEmpty) {
  MorphologyReport report;
  EXPECT_EQ(cv::countNonZero(clean_mask(blank(), {}, &report)), 0);
  EXPECT_EQ(report.regions, 0);
}

}  // namespace
}  // namespace celkit::segment
