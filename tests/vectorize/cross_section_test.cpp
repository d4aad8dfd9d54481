// Centring strokes on their ink, on lines whose middle and width are known.
#include <celkit/vectorize/cross_section.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace celkit::vectorize {
namespace {

std::vector<StrokeVertex> row_of_vertices(double y, double from, double to, double thickness) {
  std::vector<StrokeVertex> v;
  for (double x = from; x <= to; x += 1) v.push_back({{x, y}, thickness});
  return v;
}

TEST(CrossSection, LineOfEvenWidthIsCentredBetweenItsPixels) {
  // Ink rows 10 and 11: the middle is y = 10.5 and the width 2; a skeleton lies on row 10, with
  // the width the ink's area gives (line_width.h), 2.
  cv::Mat ink = cv::Mat::zeros(30, 60, CV_8U);
  ink(cv::Rect(5, 10, 50, 2)).setTo(255);
  std::vector<StrokeVertex> v = row_of_vertices(10, 10, 50, 2);
  centre_on_ink(v, ink);
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    EXPECT_NEAR(v[i].position.y, 10.5, 0.07) << i;
    EXPECT_NEAR(v[i].thickness, 2.0, 0.13) << i;
    EXPECT_EQ(v[i].position.x, 10.0 + static_cast<double>(i));  // moved across the line only
  }
  EXPECT_EQ(v.front().position, cv::Point2d(10, 10));  // the ends stay on their nodes
}

TEST(CrossSection, DiagonalLineKeepsItsWidthAcross) {
  // A 4 px wide line at 45 degrees through (30, 30): its cross-section is 4 px.
  cv::Mat ink = cv::Mat::zeros(60, 60, CV_8U);
  cv::line(ink, {5, 5}, {55, 55}, 255, 4, cv::LINE_8);
  std::vector<StrokeVertex> v;
  for (int k = 15; k <= 45; ++k) v.push_back({{k + 0.7, k - 0.7}, 3});
  centre_on_ink(v, ink);
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    EXPECT_NEAR(v[i].position.x - v[i].position.y, 0.0, 0.5) << i;  // back on the diagonal
    EXPECT_NEAR(v[i].thickness, 4.0, 1.0) << i;
  }
}

TEST(CrossSection, WhereTheSectionRunsIntoOtherInkTheVertexStays) {
  // A 2 px line crossed by a 10 px wide bar: across the bar the section is 10 px long, five times
  // the line's width, so those vertices keep their place and take the width beside the bar.
  cv::Mat ink = cv::Mat::zeros(40, 80, CV_8U);
  ink(cv::Rect(5, 20, 70, 2)).setTo(255);
  ink(cv::Rect(35, 15, 10, 12)).setTo(255);
  std::vector<StrokeVertex> v = row_of_vertices(20, 10, 70, 2);
  centre_on_ink(v, ink);
  for (const StrokeVertex& s : v) {
    const bool on_bar = s.position.x >= 35 && s.position.x <= 44;
    if (on_bar) EXPECT_EQ(s.position.y, 20.0) << s.position.x;
    EXPECT_NEAR(s.thickness, 2.0, 0.13) << s.position.x;
  }
}

TEST(CrossSection, FreeEndsReachTheTipsOfTheirInk) {
  // Ink from x = 10 to 60 (pixel centres), 3 px across; a stroke that thinning left at 12..58.
  cv::Mat ink = cv::Mat::zeros(30, 80, CV_8U);
  ink(cv::Rect(10, 14, 51, 3)).setTo(255);
  StrokeGraph g;
  g.width = 80, g.height = 30;
  g.nodes = {{0, {12, 15}, {0}}, {1, {58, 15}, {0}}};
  g.strokes = {{0, 0, 1, row_of_vertices(15, 12, 58, 3)}};
  extend_free_ends(g, ink);
  const auto& p = g.strokes[0].points;
  // The ink's pixels end at 10 and 60, their edges at 9.5 and 60.5: the tips half a pixel inside.
  EXPECT_NEAR(p.front().position.x, 10.0, 0.15);
  EXPECT_NEAR(p.back().position.x, 60.0, 0.15);
  EXPECT_EQ(p.front().thickness, 1.0);
  EXPECT_EQ(g.nodes[0].position, p.front().position);
  EXPECT_EQ(g.nodes[1].position, p.back().position);
  EXPECT_NO_THROW(g.validate());
}

TEST(CrossSection, AtAJunctionAStrokeTakesItsWidthFromBeyondTheMergedInk) {
  // A T: stroke 0 runs from the junction (node 0) to a free end; strokes 1 and 2 are the bar.
  // Stroke 0's widths from the junction out: 5 and 4 (the merged blob, at 0 and 0.5 px), then 3
  // at 2.5 px and 2 from 5 px on. Its median width is 3, so the blob is the 1.5 px around the
  // junction: its two vertices there take 3, the width of the first vertex beyond. Its free end
  // keeps its width; so do the bar's strokes, already narrower at the junction than beyond.
  StrokeGraph g;
  g.width = g.height = 40;
  g.nodes = {{0, {10, 10}, {}}, {1, {10, 30}, {}}, {2, {0, 10}, {}}, {3, {20, 10}, {}}};
  g.strokes = {{0, 0, 1, {{{10, 10}, 5}, {{10, 10.5}, 4}, {{10, 12.5}, 3}, {{10, 15}, 2}, {{10, 20}, 2}, {{10, 30}, 2}}},
               {1, 2, 0, {{{0, 10}, 2}, {{5, 10}, 2}, {{10, 10}, 1.5}}},
               {2, 0, 3, {{{10, 10}, 2}, {{10.5, 10}, 1}, {{15, 10}, 3}, {{20, 10}, 3}}}};
  g.order_strokes_ccw();
  narrow_junction_ends(g);
  const auto widths = [&](int id) { return stroke_thickness(g.strokes[static_cast<std::size_t>(id)]); };
  EXPECT_EQ(widths(0), (std::vector<double>{3, 3, 3, 2, 2, 2}));
  EXPECT_EQ(widths(1), (std::vector<double>{2, 2, 1.5}));
  EXPECT_EQ(widths(2), (std::vector<double>{2, 1, 3, 3}));
  EXPECT_NO_THROW(g.validate());
}

}  // namespace
}  // namespace celkit::vectorize
