#include <celkit/vectorize/vectorizer.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/contour/polygon_raster.h>
#include <celkit/core/chamfer.h>
#include <celkit/core/error.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/vectorize/ink_mask.h>
#include <celkit/vectorize/potrace_outlines.h>

namespace celkit::vectorize {
namespace {

std::vector<cv::Point2d> stroke_points(const StrokeGraph& g) {
  std::vector<cv::Point2d> points;
  for (const auto& s : g.strokes) {
    const auto samples = sample_polyline(stroke_polyline(s));
    points.insert(points.end(), samples.begin(), samples.end());
  }
  return points;
}

// Nodes where at least three strokes meet.
std::vector<const StrokeNode*> junctions(const StrokeGraph& g) {
  std::vector<const StrokeNode*> j;
  for (const auto& n : g.nodes)
    if (n.is_junction()) j.push_back(&n);
  return j;
}

TEST(Vectorize, APinholeInALineIsInkNotALoopWithTwoJunctions) {
  // A line 7 px wide with specks of paper in it (2 and 4 px: where two lines run together, or
  // the ink is uneven) stays one stroke. The paper inside a drawn ring, radius 8 and 3 px wide
  // (about 50 px of paper against that line's half width squared, 4.5), stays: a closed stroke.
  cv::Mat ink(60, 200, CV_8U, cv::Scalar(0));
  cv::line(ink, {20, 30}, {120, 30}, 255, 7, cv::LINE_8);
  ink(cv::Rect(50, 30, 2, 1)) = 0;
  ink(cv::Rect(90, 29, 2, 2)) = 0;
  StrokeGraph g = vectorize_ink(ink);
  EXPECT_EQ(g.strokes.size(), 1u);
  EXPECT_TRUE(junctions(g).empty());
  cv::circle(ink, {160, 30}, 8, 255, 3, cv::LINE_8);
  g = vectorize_ink(ink);
  ASSERT_EQ(g.strokes.size(), 2u);
  EXPECT_TRUE(std::any_of(g.strokes.begin(), g.strokes.end(), [](const Stroke& s) { return s.from == s.to; }));
}

TEST(Vectorize, StraightStrokeGivesItsCentrelineAndWidth) {
  for (int width : {3, 5, 9}) {
    cv::Mat ink(120, 200, CV_8U, cv::Scalar(0));
    const cv::Point2d a(30, 40), b(170, 85);
    cv::line(ink, cv::Point(a), cv::Point(b), 255, width, cv::LINE_8);
    const StrokeGraph g = vectorize_ink(ink);
    ASSERT_EQ(g.strokes.size(), 1u) << "width " << width;
    // Away from the round-off at the ends, the centreline lies on the drawn segment.
    const cv::Point2d inset = (b - a) * (static_cast<double>(width) / cv::norm(b - a));
    const auto truth = sample_polyline({a + inset, b - inset});
    EXPECT_LT(chamfer_distance(truth, stroke_points(g)).a_to_b, 0.5) << "width " << width;
    // The raster's own width (cv::line draws wider than its nominal thickness): the ink between
    // the cuts across the segment at a quarter and three quarters, per unit length.
    int middle = 0;
    for (int y = 0; y < ink.rows; ++y)
      for (int x = 0; x < ink.cols; ++x) {
        const double along = (cv::Point2d(x, y) - a).dot(b - a) / (b - a).dot(b - a);
        middle += ink.at<uchar>(y, x) && along >= 0.25 && along <= 0.75;
      }
    const double drawn = middle / (0.5 * cv::norm(b - a));
    // celkit's width, interpolated along the stroke, over the middle half.
    const auto& p = g.strokes[0].points;
    for (std::size_t i = 1; i < p.size(); ++i) {
      for (double s : {0.0, 0.5}) {
        const cv::Point2d at = p[i - 1].position + s * (p[i].position - p[i - 1].position);
        const double along = (at - a).dot(b - a) / ((b - a).dot(b - a));
        if (along < 0.25 || along > 0.75) continue;
        EXPECT_NEAR((1 - s) * p[i - 1].thickness + s * p[i].thickness, drawn, 0.1 * drawn) << "width " << width;
      }
    }
  }
}

// The graph's only junction, checked to have `degree` strokes within `tolerance` px of `at`.
const StrokeNode* only_junction(const StrokeGraph& g, std::size_t degree, cv::Point2d at, double tolerance) {
  const auto j = junctions(g);
  EXPECT_EQ(j.size(), 1u);
  if (j.size() != 1) return nullptr;
  EXPECT_EQ(j[0]->strokes.size(), degree);
  EXPECT_LT(cv::norm(j[0]->position - at), tolerance);
  return j[0];
}

TEST(Vectorize, CrossingIsOneFourWayNodeAndATeeOneThreeWayNode) {
  cv::Mat x(160, 160, CV_8U, cv::Scalar(0));
  cv::line(x, {20, 30}, {140, 130}, 255, 5);
  cv::line(x, {20, 130}, {140, 30}, 255, 5);
  const StrokeGraph gx = vectorize_ink(x);
  const StrokeNode* jx = only_junction(gx, 4, {80, 80}, 2.0);
  ASSERT_NE(jx, nullptr);
  // Counter-clockwise on screen from the stroke to the lower right: upper right, upper left, lower left.
  std::vector<double> angles;
  for (int id : jx->strokes) {
    const auto& s = gx.stroke(id);
    const cv::Point2d far = s.from == jx->id ? s.points.back().position : s.points.front().position;
    angles.push_back(std::atan2(-(far.y - 80), far.x - 80));
  }
  for (std::size_t k = 1; k < angles.size(); ++k) EXPECT_GT(angles[k], angles[k - 1]);

  cv::Mat t(160, 160, CV_8U, cv::Scalar(0));
  cv::line(t, {20, 40}, {140, 40}, 255, 5);
  cv::line(t, {80, 40}, {80, 140}, 255, 5);
  only_junction(vectorize_ink(t), 3, {80, 40}, 2.5);
  // Lines of unequal width crossing at 20 and 57 degrees: the plain skeleton splits each crossing
  // into two 3-way nodes, celkit keeps one 4-way node.
  for (const auto& [w1, w2, dy] : std::vector<std::tuple<int, int, int>>{{9, 5, 20}, {5, 5, 60}, {13, 3, 20}}) {
    cv::Mat narrow(200, 240, CV_8U, cv::Scalar(0));
    cv::line(narrow, {10, 100 - dy}, {230, 100 + dy}, 255, w1);
    cv::line(narrow, {10, 100 + dy}, {230, 100 - dy}, 255, w2);
    SCOPED_TRACE(std::to_string(w1) + "/" + std::to_string(w2) + "/" + std::to_string(dy));
    EXPECT_EQ(junctions(plain_skeleton(narrow)).size(), 2u);
    only_junction(vectorize_ink(narrow), 4, {120, 100}, 3.0);
  }
}

TEST(Vectorize, SharpCornerIsASalientPoint) {
  cv::Mat v(140, 160, CV_8U, cv::Scalar(0));
  cv::line(v, {20, 20}, {80, 120}, 255, 3);
  cv::line(v, {80, 120}, {140, 20}, 255, 3);
  const StrokeGraph g = vectorize_ink(v);
  ASSERT_EQ(g.strokes.size(), 2u);
  bool corner = false;
  for (const auto& n : g.nodes) corner |= n.is_corner() && cv::norm(n.position - cv::Point2d(80, 120)) < 3;
  EXPECT_TRUE(corner);
}

TEST(Vectorize, SmallGapIsClosedAndSpursArePruned) {
  cv::Mat ink(100, 200, CV_8U, cv::Scalar(0));
  cv::line(ink, {20, 50}, {97, 50}, 255, 3);
  cv::line(ink, {101, 50}, {180, 50}, 255, 3);  // a 3 px break
  cv::line(ink, {60, 50}, {60, 47}, 255, 3);    // a bump, shorter than the line is wide
  const StrokeGraph g = vectorize_ink(ink);
  EXPECT_EQ(g.strokes.size(), 1u);
  EXPECT_TRUE(junctions(g).empty());
}

TEST(Vectorize, ADotOfInkIsAStrokeOfItsOwn) {
  // A 3 x 3 dot beside a line: the line one stroke, the dot another, as wide as the dot.
  cv::Mat ink = cv::Mat::zeros(40, 60, CV_8U);
  ink(cv::Rect(5, 10, 50, 3)).setTo(255);
  ink(cv::Rect(29, 29, 3, 3)).setTo(255);
  const StrokeGraph g = vectorize_ink(ink);
  ASSERT_EQ(g.strokes.size(), 2u);
  const Stroke& dot = g.strokes[0].points[0].position.y > 20 ? g.strokes[0] : g.strokes[1];
  double widest = 0;
  for (const auto& v : dot.points) {
    EXPECT_LE(cv::norm(v.position - cv::Point2d(30, 30)), 1.5);  // on the dot (its tips at its edge)
    widest = std::max(widest, v.thickness);
  }
  EXPECT_NEAR(widest, 3, 0.5);
  EXPECT_EQ(g.chains.size(), 2u);
}

TEST(Vectorize, ASliverAlongTheFrameIsPaperAndALineTheFrameCutsRunsStraightToIt) {
  // Lines 5 px wide. Along the bottom edge, rows of ink 1 px deep, 20 and 2 px long: the fringe
  // of lines just outside the frame, not drawn in it (traced, the short one would be a dot). A
  // line that runs off the right edge stays, and goes on straight to the edge (thinning keeps the
  // border's pixels, which would bend it).
  cv::Mat ink = cv::Mat::zeros(60, 100, CV_8U);
  cv::line(ink, {20, 20}, {99, 20}, 255, 5, cv::LINE_8);
  ink(cv::Rect(30, 59, 20, 1)).setTo(255);
  ink(cv::Rect(70, 59, 2, 1)).setTo(255);
  const StrokeGraph g = vectorize_ink(ink);
  ASSERT_EQ(g.strokes.size(), 1u);
  for (const auto& v : g.strokes[0].points) EXPECT_NEAR(v.position.y, 20, 1.0) << v.position.x;
  EXPECT_GT(arc_length(stroke_polyline(g.strokes[0])), 75);
}

TEST(Vectorize, TwoRingsThatTouchAreTwoClosedLinesAndTwoLinesThatCrossACrossing) {
  // Two rings of radius 20, lines 4 px wide, their centrelines 4 px apart where they touch: the
  // ink there is two lines thick, and each ring goes on round its own side. Two closed lines.
  cv::Mat ink = cv::Mat::zeros(80, 130, CV_8U);
  cv::circle(ink, {40, 40}, 20, 255, 4, cv::LINE_8);
  cv::circle(ink, {84, 40}, 20, 255, 4, cv::LINE_8);
  const StrokeGraph g = vectorize_ink(ink);
  EXPECT_TRUE(junctions(g).empty());
  ASSERT_EQ(g.chains.size(), 2u);
  for (const auto& chain : g.chains) {
    const Stroke& first = g.stroke(chain.strokes.front());
    const Stroke& last = g.stroke(chain.strokes.back());
    EXPECT_TRUE(first.from == last.to || first.from == last.from || first.to == last.to) << "closed";
  }
  // Two straight lines as wide, crossing at 30 degrees: their inks overlap, one line thick where
  // they cross, and they stay one four-way junction with a line through it each way.
  cv::Mat cross = cv::Mat::zeros(80, 130, CV_8U);
  const double half = 15 * CV_PI / 180;
  for (const double a : {half, -half})
    cv::line(cross, cv::Point(cvRound(65 - 60 * std::cos(a)), cvRound(40 - 60 * std::sin(a))),
             cv::Point(cvRound(65 + 60 * std::cos(a)), cvRound(40 + 60 * std::sin(a))), 255, 4, cv::LINE_8);
  const StrokeGraph x = vectorize_ink(cross);
  ASSERT_EQ(junctions(x).size(), 1u);
  EXPECT_EQ(junctions(x)[0]->strokes.size(), 4u);
  EXPECT_EQ(x.chains.size(), 2u);
}

TEST(Vectorize, ATaperedLineIsDrawnAgainAsItsRaster) {
  // A brush stroke along a gentle arc, 8 px wide at its butt (a round end at x = 30) tapering
  // linearly to a point at x = 250: as a pen with falling pressure draws it.
  cv::Mat ink = cv::Mat::zeros(120, 280, CV_8U);
  const auto centre = [](double x) { return cv::Point2d(x, 60 + 20 * std::sin((x - 30) / 140)); };
  std::vector<cv::Point> outline;
  for (double x = 30; x <= 250; x += 1) outline.emplace_back(centre(x) + cv::Point2d(0, -4 * (250 - x) / 220));
  for (double x = 250; x >= 30; x -= 1) outline.emplace_back(centre(x) + cv::Point2d(0, 4 * (250 - x) / 220));
  cv::fillPoly(ink, std::vector<std::vector<cv::Point>>{outline}, 255, cv::LINE_8);
  cv::circle(ink, cv::Point(centre(30)), 4, 255, cv::FILLED, cv::LINE_8);
  const StrokeGraph g = vectorize_ink(ink);
  ASSERT_EQ(g.chains.size(), 1u);
  // Drawn again at its widths it covers its raster: measured IoU 0.962, the plain skeleton's
  // 0.880 (its widths from the distance to the paper, its ends short of the tips) ...
  const auto iou_with_ink = [&](const StrokeGraph& graph) {
    const cv::Mat drawn = render_strokes_antialiased(graph, ink.size()) > 127;
    return cv::countNonZero(drawn & ink) / static_cast<double>(cv::countNonZero(drawn | ink));
  };
  EXPECT_GT(iou_with_ink(g), 0.95);
  EXPECT_GT(iou_with_ink(g), iou_with_ink(plain_skeleton(ink)) + 0.05);
  // ... its width falls with the raster's (the polygon's width plus the pixel its fill adds),
  // within 0.75 px (measured: 0.51 at worst), from the butt to the tip ...
  for (const auto& s : g.strokes)
    for (const auto& v : s.points) {
      const double x = v.position.x;
      if (x < 40 || x > 240) continue;
      EXPECT_NEAR(v.thickness, 8 * (250 - x) / 220 + 1, 0.75) << "at x = " << x;
    }
  // ... and it reaches both ends of the ink, half a pixel inside them (measured 27.03 and 250.0).
  double left = 1e9, right = 0;
  for (const auto& n : g.nodes) left = std::min(left, n.position.x), right = std::max(right, n.position.x);
  EXPECT_NEAR(left, 26.5, 1.0);
  EXPECT_NEAR(right, 249.5, 1.0);
}

TEST(InkMask, ColouredInkOnUnevenPaperBlankAndBlack) {
  cv::Mat page(200, 300, CV_8UC3);
  for (int y = 0; y < page.rows; ++y)
    for (int x = 0; x < page.cols; ++x) page.at<cv::Vec3b>(y, x) = cv::Vec3b(230 - x / 6, 220 - x / 6, 200 - y / 8);  // a shadow
  EXPECT_EQ(cv::countNonZero(ink_mask(page)), 0);  // blank paper: no ink
  EXPECT_TRUE(vectorize_image(page).strokes.empty());
  cv::line(page, {30, 100}, {270, 100}, cv::Scalar(200, 40, 40), 4);   // red ink
  cv::line(page, {150, 20}, {150, 180}, cv::Scalar(60, 60, 200), 4);  // blue ink
  const cv::Mat ink = ink_mask(page);
  cv::Mat expected(page.size(), CV_8U, cv::Scalar(0));
  cv::line(expected, {30, 100}, {270, 100}, 255, 4);
  cv::line(expected, {150, 20}, {150, 180}, 255, 4);
  EXPECT_EQ(cv::countNonZero(ink != expected), 0);
  EXPECT_THROW(ink_mask(cv::Mat(50, 50, CV_8UC3, cv::Scalar(0, 0, 0))), InputError);
}

}  // namespace
}  // namespace celkit::vectorize

namespace celkit::vectorize {
namespace {

TEST(PotraceOutlines, ASquareWithAHoleFillsBackToItself) {
  cv::Mat ink(80, 100, CV_8U, cv::Scalar(0));
  ink(cv::Rect(20, 15, 50, 40)).setTo(255);
  ink(cv::Rect(35, 25, 12, 10)).setTo(0);
  const auto outlines = potrace_outlines(ink);
  ASSERT_EQ(outlines.size(), 2u) << "outlines";  // the outer edge and the hole
  // potrace rounds the corners a little; the filled outlines cover the same pixels otherwise.
  const cv::Mat filled = contour::rasterize_polygons(outlines, ink.size());
  EXPECT_LE(cv::countNonZero(filled != ink), 16);
}

TEST(RenderStrokes, AStrokeIsDrawnAtItsWidth) {
  StrokeGraph g;
  g.width = 60, g.height = 40;
  g.nodes = {{0, {10, 20}, {0}}, {1, {50, 20}, {0}}};
  g.strokes = {{0, 0, 1, {{{10, 20}, 5.0}, {{50, 20}, 5.0}}}};
  const cv::Mat ink = render_strokes(g, {60, 40});
  EXPECT_EQ(cv::countNonZero(ink.col(30)), 5);   // 5 px across the middle
  EXPECT_EQ(ink.at<uchar>(20, 8), 255);   // a round end reaches past the last vertex ...
  EXPECT_EQ(ink.at<uchar>(20, 54), 0);    // ... by half the width
  EXPECT_EQ(ink.at<uchar>(17, 8), 0);     // and is round, not square
}

}  // namespace
}  // namespace celkit::vectorize
