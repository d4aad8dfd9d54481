// The line-art fill on drawn outlines whose answer is known: a closed outline fills exactly, a
// gap closes or stays open as the cut's rule says, a wide bay stays open.
#include <celkit/segment/line_art_fill.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace celkit::segment {
namespace {

constexpr int kSize = 200;
const cv::Rect kSquare(50, 50, 100, 100);  // outline 3 px thick, inside 94 x 94
const cv::Rect kInside(53, 53, 94, 94);

cv::Mat square_outline(int gap = 0) {
  cv::Mat ink = cv::Mat::zeros(kSize, kSize, CV_8U);
  ink(kSquare).setTo(255);
  ink(kInside).setTo(0);
  if (gap > 0) ink(cv::Rect(100 - gap / 2, 50, gap, 3)).setTo(0);  // in the top side
  return ink;
}

LineArtFillOptions with_cost(double k) {
  LineArtFillOptions o;
  o.paper_cut_cost = k;
  return o;
}

TEST(LineArtFill, ClosedOutlineFillsExactlyItsInside) {
  LineArtFillReport report;
  const cv::Mat out = fill_line_art(square_outline(), {}, &report);
  cv::Mat expected = cv::Mat::zeros(kSize, kSize, CV_8U);
  expected(kSquare).setTo(255);
  EXPECT_EQ(cv::countNonZero(out != expected), 0);
  EXPECT_EQ(report.closed_area, 94 * 94);
}

TEST(LineArtFill, GapClosesWhenCrossingItIsTheCheaperCut) {
  // A 6 px gap into a pocket with ~370 px of ink around it: crossing costs 6 (1 + K), following
  // the ink ~370, so the gap closes for K well below 60 and stays open well above.
  const cv::Mat ink = square_outline(6);
  const cv::Mat closed = fill_line_art(ink, with_cost(30));
  EXPECT_EQ(cv::countNonZero(closed(kInside)), 94 * 94);
  cv::Mat outside = closed.clone();
  outside(kSquare).setTo(0);
  EXPECT_EQ(cv::countNonZero(outside), 0);

  const cv::Mat open = fill_line_art(ink, with_cost(100));
  EXPECT_EQ(cv::countNonZero(open != ink), 0);  // the ink alone
}

TEST(LineArtFill, WideBayStaysOpen) {
  // A U: two 100 px sides 60 px apart, joined at the bottom. Closing its 60 px mouth would cost
  // far more than the ~260 px of ink around the bay.
  cv::Mat ink = cv::Mat::zeros(kSize, kSize, CV_8U);
  ink(cv::Rect(50, 50, 3, 100)).setTo(255);
  ink(cv::Rect(113, 50, 3, 100)).setTo(255);
  ink(cv::Rect(50, 147, 66, 3)).setTo(255);
  const cv::Mat out = fill_line_art(ink);
  EXPECT_EQ(cv::countNonZero(out != ink), 0);
}

TEST(LineArtFill, InkTouchingTheFrameEdgeStillEnclosesItsInside) {
  // A square cut by the frame's left edge: its inside meets the edge along 94 px, which is the
  // gap the cut must cross, against ~280 px of ink.
  cv::Mat ink = cv::Mat::zeros(kSize, kSize, CV_8U);
  ink(cv::Rect(0, 50, 100, 100)).setTo(255);
  ink(cv::Rect(0, 53, 97, 94)).setTo(0);
  const cv::Mat out = fill_line_art(ink, with_cost(1));
  EXPECT_EQ(cv::countNonZero(out(cv::Rect(1, 53, 96, 94))), 96 * 94);
}

TEST(LineArtFill, NoInkGivesBackground) {
  LineArtFillReport report;
  const cv::Mat out = fill_line_art(cv::Mat::zeros(50, 40, CV_8U), {}, &report);
  EXPECT_EQ(out.size(), cv::Size(40, 50));
  EXPECT_EQ(cv::countNonZero(out), 0);
  EXPECT_EQ(report.closed_area, 0);
}

TEST(GrowOutline, GrowsByTheMarginAsADisc) {
  cv::Mat dot = cv::Mat::zeros(21, 21, CV_8U);
  dot.at<std::uint8_t>(10, 10) = 255;
  LineArtFillOptions o;
  o.outline_margin = 3;
  const cv::Mat grown = grow_outline(dot, o);
  EXPECT_EQ(grown.at<std::uint8_t>(10, 13), 255);  // 3 px along an axis
  EXPECT_EQ(grown.at<std::uint8_t>(12, 12), 255);  // 2.8 px on the diagonal
  EXPECT_EQ(grown.at<std::uint8_t>(10, 14), 0);
  EXPECT_EQ(grown.at<std::uint8_t>(13, 13), 0);    // 4.2 px
  o.outline_margin = 0;
  EXPECT_EQ(cv::countNonZero(grow_outline(dot, o)), 1);
}

}  // namespace
}  // namespace celkit::segment
