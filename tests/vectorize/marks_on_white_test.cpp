// The scan's marks on white: what of a scan is drawing, once its paper's tone and noise are
// taken out, for scores written for renders on white paper.
#include <celkit/vectorize/faint_marks.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace celkit::vectorize {
namespace {

constexpr double kAnimeInbetInk = 0.99 * 255;  // AnimeInbet counts grey below this as ink

TEST(MarksOnWhite, ARenderOnWhitePaperComesBackAsItsOwnGrey) {
  // White paper without noise: nothing to divide out, so every grey stays, a faint mark far from
  // the ink too.
  cv::Mat page(120, 160, CV_8U, cv::Scalar(255));
  cv::line(page, {20, 30}, {140, 90}, cv::Scalar(40), 3, cv::LINE_AA);
  page.row(110).colRange(20, 140).setTo(217);  // a faint mark, 15 % dark: under the ink threshold
  const cv::Mat marks = marks_on_white(page);
  ASSERT_EQ(marks.type(), CV_8U);
  EXPECT_LE(cv::norm(marks, page, cv::NORM_INF), 1.0);
}

TEST(MarksOnWhite, APhotographedPagesGreyNoisyPaperIsWhiteAndItsLineStaysDark) {
  // A photograph: paper at 150 with grain uniform in +-6, and a line at 20. Raw, every pixel is
  // below AnimeInbet's threshold; on white, at most a thousandth of the blank paper is (its
  // noise ceiling is the 99.9th percentile), and the line keeps its contrast of 1 - 20 / 156.
  cv::Mat page(200, 200, CV_8U), grain(200, 200, CV_32S);
  cv::RNG rng(7);
  rng.fill(grain, cv::RNG::UNIFORM, -6, 7);
  grain.convertTo(page, CV_8U, 1.0, 150.0);
  cv::line(page, {30, 100}, {170, 100}, cv::Scalar(20), 4);
  ASSERT_EQ(cv::countNonZero(page >= kAnimeInbetInk), 0);
  const cv::Mat marks = marks_on_white(page);
  const cv::Mat blank = marks.rowRange(0, 80);  // over 10 px from the line
  EXPECT_LE(cv::countNonZero(blank < kAnimeInbetInk), static_cast<int>(blank.total() / 1000) + 1);
  double darkest = 0, lightest = 0;
  cv::minMaxLoc(marks.row(100).colRange(40, 160), &darkest, &lightest);
  EXPECT_LT(lightest, 255 * (1 - (1 - 20.0 / 150) + 0.05));
}

}  // namespace
}  // namespace celkit::vectorize
