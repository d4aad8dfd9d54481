// Drawing strokes, binary and antialiased, and reading SVG coordinates onto pixels: cases whose
// coverage and coordinates are known.
#include <celkit/core/stroke_raster.h>
#include <celkit/core/svg_polylines.h>

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "support/test_support.h"

namespace celkit {
namespace {

StrokeGraph horizontal_line(double y, double thickness) {
  StrokeGraph g;
  g.width = 60, g.height = 30;
  g.nodes = {{0, {5, y}, {0}}, {1, {50, y}, {0}}};
  g.strokes = {{0, 0, 1, {{{5, y}, thickness}, {{50, y}, thickness}}}};
  return g;
}

TEST(StrokeRaster, LineCoversAsManyRowsAsItIsWide) {
  const cv::Mat m = render_strokes(horizontal_line(10.5, 2), {60, 30});
  for (int y = 0; y < 30; ++y) EXPECT_EQ(m.at<std::uint8_t>(y, 30), y == 10 || y == 11 ? 255 : 0) << y;
}

TEST(StrokeRaster, AntialiasedCoverageIsTheShareOfEachPixelCovered) {
  // 2 px wide about y = 10.5: rows 10 and 11 whole. About y = 10: row 10 whole, rows 9 and 11 half.
  const cv::Mat between = render_strokes_antialiased(horizontal_line(10.5, 2), {60, 30});
  EXPECT_EQ(between.at<std::uint8_t>(10, 30), 255);
  EXPECT_EQ(between.at<std::uint8_t>(11, 30), 255);
  EXPECT_EQ(between.at<std::uint8_t>(9, 30), 0);
  EXPECT_EQ(between.at<std::uint8_t>(12, 30), 0);
  const cv::Mat on = render_strokes_antialiased(horizontal_line(10, 2), {60, 30});
  EXPECT_EQ(on.at<std::uint8_t>(10, 30), 255);
  EXPECT_NEAR(on.at<std::uint8_t>(9, 30), 128, 1);
  EXPECT_NEAR(on.at<std::uint8_t>(11, 30), 128, 1);
  EXPECT_EQ(on.at<std::uint8_t>(8, 30), 0);
}

TEST(StrokeRaster, ALineNarrowerThanAPixelIsLighterNotWider) {
  const cv::Mat thin = render_strokes_antialiased(horizontal_line(10, 0.4), {60, 30});
  EXPECT_NEAR(thin.at<std::uint8_t>(10, 30), 0.4 * 255, 1);
  EXPECT_EQ(thin.at<std::uint8_t>(9, 30), 0);
  EXPECT_EQ(thin.at<std::uint8_t>(11, 30), 0);
}

TEST(StrokeRaster, ADiagonalLineCoversItsAreaAndTouchesOnlyThePixelsItReaches) {
  // 6 px wide at 45 degrees: a pixel whose centre is within 3 - sqrt(2)/2 of the middle line
  // lies wholly inside, one beyond 3 + sqrt(2)/2 does not touch it; the total is the area.
  StrokeGraph g;
  g.width = g.height = 60;
  const double w = 6;
  g.nodes = {{0, {10, 12}, {0}}, {1, {45, 47}, {0}}};
  g.strokes = {{0, 0, 1, {{{10, 12}, w}, {{45, 47}, w}}}};
  const cv::Mat c = render_strokes_antialiased(g, {60, 60});
  for (int y = 20; y < 40; ++y)
    for (int x = 20; x < 40; ++x) {
      const double d = std::abs((y - 12) - (x - 10)) / std::sqrt(2.0);
      if (d <= w / 2 - std::sqrt(0.5)) EXPECT_EQ(c.at<std::uint8_t>(y, x), 255) << x << "," << y;
      if (d >= w / 2 + std::sqrt(0.5)) EXPECT_EQ(c.at<std::uint8_t>(y, x), 0) << x << "," << y;
    }
  const double area = 35 * std::sqrt(2.0) * w + CV_PI * w * w / 4;
  EXPECT_NEAR(cv::sum(c)[0] / 255, area, 0.01 * area);
}

TEST(StrokeRaster, LineArtIsTheCoverageBlurredAndDarkenedByTheAppearance) {
  StrokeGraph g = horizontal_line(10.5, 4);
  const cv::Mat coverage = render_strokes_antialiased(g, {60, 30});
  EXPECT_EQ(render_line_art(g).at<std::uint8_t>(10, 30), 0);  // the default: black on white
  g.appearance = {0.5, 0};
  EXPECT_NEAR(render_line_art(g).at<std::uint8_t>(10, 30), 127.5, 0.6);
  g.appearance = {0.5, 1.0};
  const cv::Mat art = render_line_art(g);
  // A blur moves ink without losing any: the total darkness is half the coverage's.
  EXPECT_NEAR(cv::sum(255 - art)[0], 0.5 * cv::sum(coverage)[0], 0.002 * cv::sum(coverage)[0]);
  EXPECT_LT(art.at<std::uint8_t>(7, 30), 255);  // the edge spreads a row past the line
  EXPECT_GT(art.at<std::uint8_t>(10, 30), 128);  // and the middle is lighter
  // The grey of line art: RGB averaged, alpha over white.
  cv::Mat rgba(1, 2, CV_8UC4, cv::Scalar(0, 0, 0, 255));
  rgba.at<cv::Vec4b>(0, 1) = {51, 102, 153, 0};
  const cv::Mat grey = line_art_grey(rgba);
  EXPECT_FLOAT_EQ(grey.at<float>(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(grey.at<float>(0, 1), 1.0f);
}

TEST(SvgPolylines, UserSpaceMapsOntoPixelCentres) {
  // An SVG's user space has pixel edges at integers: (0.5, 0.5) in viewBox "0 0 40 20" over a
  // 40 x 20 raster is pixel (0, 0)'s centre; over 80 x 40 it is the corner between four pixels.
  const auto dir = test::scratch_dir("svg_pixels");
  std::ofstream(dir / "a.svg") << "<svg viewBox=\"0 0 40 20\"><path d=\"M0.5 0.5 L10 5\"/></svg>";
  const SvgPolylines svg = read_svg_polylines(dir / "a.svg");
  EXPECT_EQ(svg_to_pixel(svg, {0.5, 0.5}, {40, 20}), cv::Point2d(0, 0));
  EXPECT_EQ(svg_to_pixel(svg, {0.5, 0.5}, {80, 40}), cv::Point2d(0.5, 0.5));
  // celkit's own SVGs say viewBox "-0.5 -0.5 W H": their coordinates are pixels already.
  std::ofstream(dir / "b.svg") << "<svg viewBox=\"-0.5 -0.5 40 20\"><path d=\"M3 4 L10 5\"/></svg>";
  EXPECT_EQ(svg_to_pixel(read_svg_polylines(dir / "b.svg"), {3, 4}, {40, 20}), cv::Point2d(3, 4));
}

}  // namespace
}  // namespace celkit
