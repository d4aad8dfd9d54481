// Rough keys consolidated: bundles of passes closed into one band, overshoots pruned, on drawings
// whose intended line is known.
#include <celkit/vectorize/consolidation.h>
#include <celkit/vectorize/vectorizer.h>

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/chamfer.h>

namespace celkit::vectorize {
namespace {

VectorizeOptions consolidating(Consolidate mode) {
  VectorizeOptions o;
  o.consolidate.mode = mode;
  return o;
}

std::size_t free_ends(const StrokeGraph& g) {
  std::size_t n = 0;
  for (const auto& node : g.nodes) n += node.is_end();
  return n;
}

// The intended line: a gentle wave across a 400x200 canvas.
cv::Point2d wave(double x) { return {x, 100 + 30 * std::sin(x / 60)}; }

// A pass over the wave, `offset` px along its normal with a slow wobble of `jitter` px, from x0
// to x1, as a 2 px line.
void draw_pass(cv::Mat& ink, double offset, double jitter, double phase, double x0, double x1) {
  std::vector<cv::Point> p;
  for (double x = x0; x <= x1; x += 2) {
    const cv::Point2d tangent = wave(x + 0.5) - wave(x - 0.5), normal(-tangent.y / cv::norm(tangent), tangent.x / cv::norm(tangent));
    const cv::Point2d q = wave(x) + (offset + jitter * std::sin(x / 23 + phase)) * normal;
    p.emplace_back(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
  }
  cv::polylines(ink, p, false, 255, 2, cv::LINE_8);
}

TEST(Consolidation, TypicalLineWidthIsTheInkOverTheLineLength) {
  for (int thickness : {2, 3, 5}) {
    cv::Mat ink(200, 200, CV_8U, cv::Scalar(0));
    cv::circle(ink, {100, 100}, 60, 255, thickness, cv::LINE_8);
    const double exact = cv::countNonZero(ink) / (2 * CV_PI * 60);
    EXPECT_NEAR(typical_line_width(ink), exact, 0.1 * exact) << "thickness " << thickness;
  }
  EXPECT_EQ(typical_line_width(cv::Mat(50, 50, CV_8U, cv::Scalar(0))), 1.0);
}

TEST(Consolidation, CloseBundlesBridgesGapsUpToItsSize) {
  cv::Mat ink(40, 80, CV_8U, cv::Scalar(0));
  ink(cv::Rect(10, 10, 60, 2)) = 255;  // two bands with a 4 px gap: rows 12 to 15
  ink(cv::Rect(10, 16, 60, 2)) = 255;
  for (double gap : {3.5, 4.0}) EXPECT_EQ(cv::countNonZero(close_bundles(ink, gap)(cv::Rect(20, 12, 40, 4))), 160) << gap;
  EXPECT_EQ(cv::countNonZero(close_bundles(ink, 2)(cv::Rect(20, 12, 40, 4))), 0);
  EXPECT_EQ(cv::countNonZero(close_bundles(ink, 0) != (ink != 0)), 0);
}

TEST(Consolidation, JitteredPassesOverOneCurveBecomeOneStrokeOnIt) {
  for (int passes : {2, 3}) {
    cv::Mat ink(200, 400, CV_8U, cv::Scalar(0));
    // Passes 3.5 px apart (gaps of 0.5 to 2.5 px between their edges), starting and ending at
    // different places, as a quick sketch overdraws a line.
    draw_pass(ink, -1.75, 0.5, 0.0, 40, 352);
    draw_pass(ink, 1.75, 0.5, 2.0, 48, 360);
    if (passes == 3) draw_pass(ink, 5.25, 0.5, 4.0, 44, 346);
    const double centre = passes == 3 ? 1.75 : 0.0;
    std::vector<cv::Point2d> truth;
    for (double x = 60; x <= 340; x += 0.5) {
      const cv::Point2d tangent = wave(x + 0.5) - wave(x - 0.5);
      truth.push_back(wave(x) + centre * cv::Point2d(-tangent.y, tangent.x) * (1 / cv::norm(tangent)));
    }
    const StrokeGraph rough = vectorize_ink(ink, consolidating(Consolidate::On));
    ASSERT_EQ(rough.chains.size(), 1u) << passes << " passes";
    std::vector<cv::Point2d> drawn;
    for (const auto& s : rough.strokes) {
      const auto samples = sample_polyline(stroke_polyline(s));
      drawn.insert(drawn.end(), samples.begin(), samples.end());
    }
    // The bundle's centre is the curve: within 1 px of it, and along all of it.
    const ChamferDistance d = chamfer_distance(truth, drawn);
    EXPECT_LT(d.a_to_b, 1.0) << passes << " passes";
    EXPECT_EQ(free_ends(rough), 2u) << passes << " passes";
    // Kept as drawn, the passes are separate lines.
    EXPECT_GE(vectorize_ink(ink, consolidating(Consolidate::Off)).chains.size(), static_cast<std::size_t>(passes));
  }
}

TEST(Consolidation, OvershootsPastACornerArePruned) {
  cv::Mat ink(200, 200, CV_8U, cv::Scalar(0));
  cv::line(ink, {50, 160}, {50, 44}, 255, 2, cv::LINE_8);  // up, 6 px past the corner at (50, 50)
  cv::line(ink, {44, 50}, {160, 50}, 255, 2, cv::LINE_8);  // right, starting 6 px before it
  const StrokeGraph rough = vectorize_ink(ink, consolidating(Consolidate::On));
  EXPECT_EQ(free_ends(rough), 2u);
  EXPECT_EQ(rough.chains.size(), 1u);
  EXPECT_EQ(free_ends(vectorize_ink(ink, consolidating(Consolidate::Off))), 4u);
}

TEST(Consolidation, AutoLeavesACleanDrawingAlone) {
  cv::Mat ink(200, 400, CV_8U, cv::Scalar(0));
  draw_pass(ink, 0, 0, 0, 40, 360);
  cv::line(ink, {200, 20}, {200, 180}, 255, 2, cv::LINE_8);
  VectorizeReport report;
  const StrokeGraph g = vectorize_ink(ink, consolidating(Consolidate::Auto), &report);
  EXPECT_FALSE(report.consolidated);
  EXPECT_LT(report.lines_per_100_widths, VectorizeOptions{}.consolidate.sketchy_lines_per_100_widths);
  EXPECT_EQ(g.chains.size(), 2u);  // the wave and the line across it
}

}  // namespace
}  // namespace celkit::vectorize
