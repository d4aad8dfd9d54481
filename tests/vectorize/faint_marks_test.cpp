// Faint marks: a line lighter than the ink threshold is traced and drawn as light as it is; shading,
// a shadow and paper noise are not marks.
#include <celkit/vectorize/faint_marks.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/stroke_raster.h>
#include <celkit/vectorize/ink_mask.h>
#include <celkit/vectorize/vectorizer.h>

namespace celkit::vectorize {
namespace {

// White paper with a black line 3 px wide (rows 9-11), the drawing's ink.
cv::Mat page_with_ink() {
  cv::Mat page(60, 80, CV_8U, cv::Scalar(255));
  page.rowRange(9, 12).colRange(10, 70).setTo(0);
  return page;
}

TEST(FaintMarks, ALineLighterThanTheInkThresholdIsTracedAsLightAsItIs) {
  // Row 40, one pixel wide at 20 % contrast: under the 25 % that ink needs at least.
  cv::Mat page = page_with_ink();
  page.row(40).colRange(10, 70).setTo(204);
  ASSERT_EQ(cv::countNonZero(ink_mask(page).rowRange(30, 50)), 0);
  VectorizeReport report;
  const StrokeGraph g = vectorize_image(page, {}, &report);
  EXPECT_NO_THROW(g.validate());
  EXPECT_EQ(report.faint_marks, 1u);
  ASSERT_EQ(g.chains.size(), 2u);
  // The mark is the strokes away from the black line: along row 40, over most of its length, at
  // the ink it holds: 0.2 of a pixel of ink across, over the lines' darkness.
  double left = 1e9, right = 0;
  for (const Stroke& s : g.strokes) {
    if (s.points.front().position.y < 30) continue;
    for (const StrokeVertex& v : s.points) {
      EXPECT_NEAR(v.position.y, 40, 0.5);
      EXPECT_NEAR(v.thickness * g.appearance.darkness, 0.2, 0.02);
      left = std::min(left, v.position.x), right = std::max(right, v.position.x);
    }
  }
  EXPECT_LT(left, 13);
  EXPECT_GT(right, 66);
  // Drawn again, the mark is as light as on paper.
  EXPECT_NEAR(render_line_art(g).at<std::uint8_t>(40, 40), 204, 8);
}

TEST(FaintMarks, AMarkIsFollowedUpToTheInkItMeets) {
  // Row 40 at 20 % contrast, through a speck of ink at column 40 (where a hatch crosses another,
  // say): the mark is found more than 2 px from the ink and followed on up to 2 px from it; the
  // pixel beside the speck is its antialiased edge.
  cv::Mat page = page_with_ink();
  page.row(40).colRange(10, 70).setTo(204);
  page.at<uchar>(40, 40) = 40;
  const cv::Mat ink = ink_mask(page);
  ASSERT_EQ(ink.at<uchar>(40, 40), 255);
  ASSERT_EQ(cv::countNonZero(ink.rowRange(30, 50)), 1);
  const cv::Mat mask = faint_mark_mask(ink_contrast(page), ink, {});
  for (const int x : {38, 42}) EXPECT_EQ(mask.at<uchar>(40, x), 255) << x;
  for (const int x : {39, 41}) EXPECT_EQ(mask.at<uchar>(40, x), 0) << x;
  EXPECT_EQ(cv::countNonZero(mask.row(37)), 0);  // the ridge only, not its flanks
}

TEST(FaintMarks, HatchesCrossingDarkerThanTheInkThresholdStayWholeMarks) {
  // Two hatches at 20 % contrast cross at (40, 40), where their ink adds up to 65 %: enough for
  // the ink threshold, and under 3/4 of the lines' darkness. Traced as ink, the speck would be a
  // dot and cut both hatches in two; it is a light fragment, traced with the faint marks.
  cv::Mat page = page_with_ink();
  page.row(40).colRange(20, 61).setTo(204);
  page.col(40).rowRange(25, 56).setTo(204);
  for (const cv::Point p : {cv::Point(40, 40), cv::Point(39, 40), cv::Point(41, 40), cv::Point(40, 39), cv::Point(40, 41)})
    page.at<uchar>(p) = 89;
  const cv::Mat contrast = ink_contrast(page), ink = ink_mask(page);
  ASSERT_EQ(cv::countNonZero(ink.rowRange(25, 56)), 5);
  EXPECT_EQ(cv::countNonZero(light_fragments(contrast, ink)), 5);
  EXPECT_EQ(cv::countNonZero(light_fragments(contrast, ink).rowRange(0, 20)), 0);  // the black line is not light
  VectorizeReport report;
  const StrokeGraph g = vectorize_image(page, {}, &report);
  EXPECT_NO_THROW(g.validate());
  EXPECT_EQ(report.faint_marks, 2u);
  // Each hatch is one line through the crossing, along its row or column, over most of its length.
  int along_row = 0, along_column = 0;
  for (const StrokeChain& c : g.chains) {
    const Stroke& first = g.strokes[static_cast<std::size_t>(c.strokes.front())];
    if (first.points.front().position.y < 20) continue;
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const int id : c.strokes)
      for (const StrokeVertex& v : g.strokes[static_cast<std::size_t>(id)].points)
        x0 = std::min(x0, v.position.x), x1 = std::max(x1, v.position.x), y0 = std::min(y0, v.position.y),
        y1 = std::max(y1, v.position.y);
    if (x1 - x0 > 30 && y1 - y0 < 2) ++along_row;
    if (y1 - y0 > 22 && x1 - x0 < 2) ++along_column;
  }
  EXPECT_EQ(along_row, 1);
  EXPECT_EQ(along_column, 1);
}

// Five hatches each way, 7 px apart, crossing at about 80 degrees, each a pixel wide at 35 %
// contrast (antialiased: drawn 4x larger and averaged down), their ink adding up where they
// cross, inside a black frame 3 px wide: the 25 crossings of `grid_crossings()`.
cv::Mat hatch_grid() {
  constexpr int kSize = 120, kScale = 4;
  cv::Mat sum(kSize, kSize, CV_32F, cv::Scalar(0));
  for (int k = 0; k < 5; ++k) {
    for (const auto& [p, q] : {std::pair{cv::Point(30 + 7 * k, 40), cv::Point(60 + 7 * k, 90)},
                               std::pair{cv::Point(40, 50 + 7 * k), cv::Point(90, 30 + 7 * k)}}) {
      cv::Mat big(kSize * kScale, kSize * kScale, CV_32F, cv::Scalar(0)), line;
      cv::line(big, p * kScale, q * kScale, cv::Scalar(1.0), kScale);
      cv::resize(big, line, sum.size(), 0, 0, cv::INTER_AREA);
      sum += line;
    }
  }
  cv::Mat page = 1.0 - cv::min(0.35 * sum, 1.0);
  cv::rectangle(page, {8, 8}, {111, 111}, cv::Scalar(0.0), 3);
  page.convertTo(page, CV_8U, 255);
  return page;
}

std::vector<cv::Point2d> grid_crossings() {
  std::vector<cv::Point2d> out;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      // (30 + 7i, 40) + s (30, 50) = (40, 50 + 7j) + u (50, -20)
      const cv::Matx22d m(30, -50, 50, 20);
      const cv::Vec2d su = m.inv() * cv::Vec2d(10 - 7.0 * i, 10 + 7.0 * j);
      out.emplace_back(30 + 7.0 * i + 30 * su[0], 40 + 50 * su[0]);
    }
  return out;
}

TEST(FaintMarks, AGridOfHatchesTracesAsItsHatchesNotOneJunction) {
  // Measured: 14 faint lines for the 10 hatches, a junction within 3 px of 21 of the 25
  // crossings, no node of more than 6 strokes. While the darker crossings were traced as ink
  // (and the marks' surround was a blur), the grid came out in 37 lines with 1 junction and 72
  // ends.
  VectorizeReport report;
  const StrokeGraph g = vectorize_image(hatch_grid(), {}, &report);
  EXPECT_NO_THROW(g.validate());
  EXPECT_FALSE(report.consolidated);
  EXPECT_GE(report.faint_marks, 10u);
  EXPECT_LE(report.faint_marks, 14u);
  int found = 0;
  std::size_t widest = 0;
  for (const StrokeNode& n : g.nodes) widest = std::max(widest, n.strokes.size());
  for (const cv::Point2d& c : grid_crossings()) {
    bool near = false;
    for (const StrokeNode& n : g.nodes) near |= n.strokes.size() >= 3 && cv::norm(n.position - c) < 3;
    found += near;
  }
  std::printf("%zu faint lines, %d crossings found, widest node %zu\n", report.faint_marks, found, widest);
  EXPECT_GE(found, 20);
  EXPECT_LE(widest, 6u);
}

TEST(FaintMarks, ShadingAShadowAndPaperNoiseAreNotMarks) {
  cv::Mat page = page_with_ink();
  cv::Mat grey;
  page.convertTo(grey, CV_32F, 1.0 / 255);
  for (int x = 0; x < 80; ++x) grey.col(x).rowRange(25, 60) -= 0.2f * static_cast<float>(x) / 79;  // a shadow
  cv::circle(grey, {40, 42}, 8, cv::Scalar(0.85), cv::FILLED);                                 // shading
  cv::Mat noise(grey.size(), CV_32F);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0, 0.02);
  grey += noise;
  const cv::Mat ink = ink_mask(grey);
  ASSERT_EQ(cv::countNonZero(ink.rowRange(25, 60)), 0);
  EXPECT_EQ(cv::countNonZero(faint_mark_mask(ink_contrast(grey), ink, {})), 0);
}

TEST(FaintMarks, AppendedMarksTakeNewIds) {
  StrokeGraph lines, marks;
  lines.width = marks.width = 20, lines.height = marks.height = 20;
  lines.nodes = {{0, {1, 1}, {0}}, {1, {9, 1}, {0}}};
  lines.strokes = {{0, 0, 1, {{{1, 1}, 1}, {{9, 1}, 1}}}};
  lines.chains = {{0, {0}}};
  marks = lines;
  append_marks(lines, marks);
  EXPECT_NO_THROW(lines.validate());
  ASSERT_EQ(lines.strokes.size(), 2u);
  EXPECT_EQ(lines.strokes[1].id, 1);
  EXPECT_EQ(lines.strokes[1].from, 2);
  EXPECT_EQ(lines.chains[1].strokes, std::vector<int>{1});
}

}  // namespace
}  // namespace celkit::vectorize
