// The lines' look fitted to a scan: on line art drawn with a known appearance, the fit finds it.
#include <celkit/vectorize/line_appearance.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <celkit/core/stroke_raster.h>

namespace celkit::vectorize {
namespace {

// A ring of 12 strokes and a bar, 3 px wide, on 120 x 100.
StrokeGraph drawing() {
  StrokeGraph g;
  g.width = 120, g.height = 100;
  for (int k = 0; k < 12; ++k) {
    const double a = k * CV_PI / 6, b = (k + 1) * CV_PI / 6;
    g.nodes.push_back({k, {60 + 30 * std::cos(a), 50 + 30 * std::sin(a)}, {}});
    Stroke s{k, k, (k + 1) % 12, {}};
    for (double t = 0; t <= 1.0001; t += 0.25) {
      const double c = (1 - t) * a + t * b;
      s.points.push_back({{60 + 30 * std::cos(c), 50 + 30 * std::sin(c)}, 3});
    }
    g.strokes.push_back(std::move(s));
  }
  g.nodes.push_back({12, {10, 90}, {}});
  g.nodes.push_back({13, {110, 92}, {}});
  g.strokes.push_back({12, 12, 13, {{{10, 90}, 3}, {{110, 92}, 3}}});
  g.order_strokes_ccw();
  return g;
}

TEST(LineAppearance, TheFitFindsTheLookTheDrawingWasDrawnIn) {
  for (const LineAppearance look : {LineAppearance{1, 0}, LineAppearance{0.6, 0.75}, LineAppearance{0.35, 1.5}}) {
    StrokeGraph drawn = drawing();
    drawn.appearance = look;
    const cv::Mat scan = render_line_art(drawn);
    const LineAppearance fitted = fit_line_appearance(drawing(), scan);
    EXPECT_NEAR(fitted.darkness, look.darkness, 0.02) << look.darkness << " " << look.edge_blur_px;
    EXPECT_EQ(fitted.edge_blur_px, look.edge_blur_px) << look.darkness << " " << look.edge_blur_px;
  }
}

TEST(LineAppearance, GreyPaperLowersTheContrastNotTheFit) {
  // The same lines on paper 0.8 light: their darkness above the paper is 0.8 of what it was.
  StrokeGraph drawn = drawing();
  drawn.appearance = {0.6, 0.5};
  cv::Mat scan;
  render_line_art(drawn).convertTo(scan, CV_8U, 0.8);
  const LineAppearance fitted = fit_line_appearance(drawing(), scan);
  EXPECT_NEAR(fitted.darkness, 0.48, 0.02);
  EXPECT_EQ(fitted.edge_blur_px, 0.5);
  EXPECT_EQ(fit_line_appearance(StrokeGraph{120, 100, {}, {}, {}, {}}, scan), LineAppearance{});  // nothing drawn
}

}  // namespace
}  // namespace celkit::vectorize
