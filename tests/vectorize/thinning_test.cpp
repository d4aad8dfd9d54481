#include <celkit/vectorize/thinning.h>

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include <celkit/core/image_io.h>
#include <celkit/vectorize/ink_mask.h>

#include "support/test_support.h"

namespace celkit::vectorize {
namespace {

cv::Mat opencv_thinning(const cv::Mat& ink) {
  cv::Mat out;
  cv::ximgproc::thinning(ink != 0, out, cv::ximgproc::THINNING_GUOHALL);
  return out;
}

int differing_pixels(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero(a != b); }

TEST(Thinning, AOnePixelLineAndAnIsolatedDotAreTheirOwnSkeleton) {
  cv::Mat ink(40, 60, CV_8U, cv::Scalar(0));
  cv::line(ink, {5, 20}, {50, 20}, cv::Scalar(255), 1);
  ink.at<uchar>(5, 5) = 255;
  EXPECT_EQ(differing_pixels(thin_ink(ink), ink), 0);
}

TEST(Thinning, AWideBarThinsToOneLineAlongItsMiddle) {
  cv::Mat ink(40, 80, CV_8U, cv::Scalar(0));
  cv::rectangle(ink, cv::Rect(10, 15, 60, 7), cv::Scalar(255), cv::FILLED);  // rows 15..21
  const cv::Mat skeleton = thin_ink(ink);
  // Every skeleton pixel lies within a pixel of the middle row, and the line spans the bar
  // less its half width at each end.
  std::vector<cv::Point> on;
  cv::findNonZero(skeleton, on);
  ASSERT_FALSE(on.empty());
  int left = 80, right = 0;
  for (const cv::Point p : on) {
    EXPECT_NEAR(p.y, 18, 1);
    left = std::min(left, p.x), right = std::max(right, p.x);
  }
  EXPECT_LE(left, 14);
  EXPECT_GE(right, 65);
  for (int x = left; x <= right; ++x) EXPECT_EQ(cv::countNonZero(skeleton.col(x)), 1) << "column " << x;
}

TEST(Thinning, IsOpenCvsGuoHallPixelForPixelOnRandomBlobsThatTouchTheBorder) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coordinate(-5, 125), radius(1, 9), width(1, 6);
  for (int trial = 0; trial < 20; ++trial) {
    cv::Mat ink(120, 120, CV_8U, cv::Scalar(0));
    for (int k = 0; k < 12; ++k) {
      const int x0 = coordinate(rng), y0 = coordinate(rng);
      const int x1 = coordinate(rng), y1 = coordinate(rng);
      const int r = radius(rng), w = width(rng);
      cv::line(ink, {x0, y0}, {x1, y1}, cv::Scalar(255), w);
      cv::circle(ink, {x1, y1}, r, cv::Scalar(255), cv::FILLED);
    }
    EXPECT_EQ(differing_pixels(thin_ink(ink), opencv_thinning(ink)), 0) << "trial " << trial;
  }
}

TEST(Thinning, IsOpenCvsGuoHallPixelForPixelOnRealScans) {
  for (const char* scan : {"kid/lineart/frame_0000.png", "jostc/clean/raster/7-0.png", "jostc/rough/raster/20-0.png"}) {
    const cv::Mat ink = ink_mask(read_image(test::data_dir() / scan));
    EXPECT_EQ(differing_pixels(thin_ink(ink), opencv_thinning(ink)), 0) << scan;
  }
}

}  // namespace
}  // namespace celkit::vectorize
