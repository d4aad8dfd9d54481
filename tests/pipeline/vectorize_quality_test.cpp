// Vectorization of real line art against its vector ground truth, celkit and the plain thinning
// skeleton in the same run: kid frame 0 (visible strokes of kid/vector_gt against kid/lineart),
// jostc clean keys 2-0, 4-0 and 7-0 (SVG centrelines, viewBox 675 onto the raster); jostc rough keys
// 20-0, 24-0 and 30-0 consolidated (their truth: the clean lines the sketch was meant to be).
#include <algorithm>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/pipeline/evaluate_vectorization.h>
#include <celkit/vectorize/consolidation.h>
#include <celkit/vectorize/ink_mask.h>
#include <celkit/vectorize/vectorizer.h>
#include "support/test_support.h"

namespace celkit::pipeline {
namespace {

struct Case {
  const char* scan;
  const char* truth;
  bool visible_only;
  double chamfer_to, chamfer_from;  // celkit's measured figures (px), which must hold within 0.02
  double ink_iou;                   // celkit's redraw against the scan's ink, within 0.01
  double line_ratio;                // celkit's chains (drawn lines) per true stroke, within 0.05
  double junction_f1;               // celkit's junction F1 at 3 px, within 0.03
};

TEST(VectorizeQuality, RealLineArtAgainstGroundTruth) {
  // Measured (celkit / plain skeleton):
  //   kid       Chamfer 0.209 / 0.351 to truth, 0.476 / 0.524 from it; junction P 0.811 / 0.790,
  //             R 0.615 / 0.754 (F1 0.699 / 0.772); end P 0.457 / 0.381, R 0.263 / 0.320; strokes
  //             358 / 419 for 123 (dots among them, both trace them: the blush's hatching breaks
  //             into specks of ink); ink IoU 0.875 / 0.673; lines are chains through junctions.
  //             A stroke ending tangentially on a line is a junction where it parts from it
  //             (vector_truth.h): F1 0.667 before.
  //   jostc 2-0 Chamfer 0.487 / 0.552 and 0.550 / 0.602; junction P 0.769 / 0.643, R 0.909 / 0.818
  //             (F1 0.833 / 0.720); end P 0.714 / 0.500; ink IoU 0.925 / 0.810; 18 lines for 12
  //             (1.50). Its T-junctions lie where the drawn lines cross, not at the skeleton's
  //             branch point (junction_placement.h): F1 0.750 before. A 5 px sliver of ink on its
  //             bottom row, the fringe of a line outside the frame, is paper: Chamfer 0.993 before.
  //   jostc 4-0 Chamfer 0.449 / 0.470 and 0.438 / 0.455; junction P 0.750 / 0.474, R 0.900 / 0.900
  //             (F1 0.818); end P 0.750 / 0.706; ink IoU 0.952 / 0.845; 25 lines for 24 (1.04).
  //             Two pairs of its lines touch side by side without crossing
  //             (separate_touching_lines): F1 0.750 before.
  //   jostc 7-0 Chamfer 0.412 / 0.470 and 0.458 / 0.494; junction P 0.699 / 0.582, R 0.720 / 0.850
  //             (F1 0.709); ink IoU 0.947 / 0.810; 73 lines for 55 (1.33). Its double outlines
  //             are stitched by short rungs, each end a T (merge_junctions): F1 0.663 before. Stems
  //             under 25 degrees to their bar stay at their parting (junction_placement.h): 0.700
  //             before.
  // celkit's strokes lie on the middle of their ink (cross_section.h), the skeleton's half a pixel
  // off on lines of even width, and they meet without the blob of merged ink at a junction
  // (narrow_junction_ends: kid 0.845 -> 0.849, 2-0 0.909 -> 0.917), and their widths are
  // measured on the ink's smooth boundary, not its pixels' staircase (kid 0.849 -> 0.876, 2-0
  // 0.917 -> 0.926, 4-0 0.939 -> 0.950). Its cleanup buys end (and
  // on jostc junction) precision; it loses part of the kid's hatch marks (short 1 px strokes in
  // small grids, collapsed by junction merging); its dots (a lone skeleton pixel each) keep the
  // specks.
  for (const Case& c :
       {Case{"kid/lineart/frame_0000.png", "kid/vector_gt/frame_0000_centerlines.svg", true, 0.226, 0.500, 0.876, 1.61, 0.699},
        Case{"jostc/clean/raster/2-0.png", "jostc/clean/svg/2-0.svg", false, 0.487, 0.550, 0.925, 1.50, 0.833},
        Case{"jostc/clean/raster/4-0.png", "jostc/clean/svg/4-0.svg", false, 0.449, 0.438, 0.952, 1.04, 0.818},
        Case{"jostc/clean/raster/7-0.png", "jostc/clean/svg/7-0.svg", false, 0.413, 0.457, 0.945, 1.33, 0.709}}) {
    const cv::Mat image = read_image(test::data_dir() / c.scan);
    const cv::Mat ink = vectorize::ink_mask(image), marks = vectorize::marks_on_white(image);
    const VectorTruth truth = read_vector_truth(test::data_dir() / c.truth, image.size(), c.visible_only ? ink : cv::Mat(),
                                                vectorize::typical_line_width(ink));
    VectorScores scores[2];
    double ink_iou[2];
    vectorize::VectorizeReport report;
    for (bool plain : {false, true}) {
      const StrokeGraph g = plain ? vectorize::plain_skeleton(ink) : vectorize::vectorize_ink(ink, {}, &report);
      const VectorScores s = scores[plain] = score_vectorization(g, truth);
      ink_iou[plain] = score_ink(render_strokes_antialiased(g, ink.size()), render_line_art(g), ink, image, marks).iou;
      std::printf("%-28s %-8s chamfer %.3f / %.3f px, junctions P %.3f R %.3f, ends P %.3f R %.3f, strokes %zu / %zu (%.2f), "
                  "ink IoU %.4f\n",
                  c.scan, plain ? "skeleton" : "celkit", s.chamfer_to_truth, s.chamfer_from_truth, s.junction_precision,
                  s.junction_recall, s.end_precision, s.end_recall, s.strokes, s.truth_strokes, s.stroke_ratio(), ink_iou[plain]);
    }
    const VectorScores& ours = scores[0];
    const VectorScores& plain = scores[1];
    EXPECT_FALSE(report.consolidated) << c.scan;  // clean line art is kept as drawn
    EXPECT_LE(ours.chamfer_to_truth, c.chamfer_to + 0.02) << c.scan;
    EXPECT_LE(ours.chamfer_from_truth, c.chamfer_from + 0.02) << c.scan;
    EXPECT_GE(ink_iou[0], c.ink_iou - 0.01) << c.scan;
    EXPECT_GT(ink_iou[0], ink_iou[1] + 0.05) << c.scan;  // the redraw covers its ink, the skeleton's does not
    EXPECT_GE(ours.end_precision, plain.end_precision) << c.scan;
    if (!c.visible_only) EXPECT_GT(ours.junction_precision, plain.junction_precision) << c.scan;
    EXPECT_GT(ours.strokes, ours.truth_strokes) << c.scan;  // both over-segment against the truth
    EXPECT_LE(ours.line_ratio(), c.line_ratio + 0.05) << c.scan;
    EXPECT_GE(ours.junction_f1(), c.junction_f1 - 0.03) << c.scan;
    EXPECT_LT(ours.lines, ours.strokes) << c.scan;
    // Chaining through junctions costs a little purity, never most of it (measured: kid 0.846,
    // 2-0 0.850, 4-0 0.862; the plain skeleton's single strokes 0.937, 0.984, 0.946).
    EXPECT_GT(ours.line_purity, 0.8) << c.scan;
  }
}

TEST(VectorizeQuality, TheRedrawWithItsFaintMarksMatchesTheScan) {
  // `celkit eval vectorize` as the user runs it: the scan vectorized with its faint marks, drawn
  // again antialiased in its fitted look, against the scan. Measured (celkit / plain skeleton /
  // potrace): kid redraw 0.442 / 0.802 / 1.884, ink IoU 0.876 / 0.673 / 0.847; with the 4 x 4
  // supersampling and no faint marks it was 0.776 and 0.836. jostc 4-0: redraw 7.00 (7.42 with
  // the supersampling), ink IoU 0.950; its JPEG ringing around every line gives no marks.
  VectorizationEvalOptions visible;
  visible.visible_only = true;
  const VectorizationComparison kid = compare_vectorization(test::data_dir() / "kid/lineart/frame_0000.png",
                                                            test::data_dir() / "kid/vector_gt/frame_0000_centerlines.svg", visible);
  ASSERT_EQ(kid.ink.size(), 4u);
  EXPECT_LT(kid.ink[0].scores.redraw_chamfer, 0.50);
  EXPECT_LT(kid.ink[0].scores.redraw_chamfer, kid.ink[1].scores.redraw_chamfer - 0.2);
  EXPECT_LT(kid.ink[0].scores.redraw_chamfer, kid.ink[2].scores.redraw_chamfer);
  EXPECT_GT(kid.ink[0].scores.iou, 0.865);
  EXPECT_GT(kid.report->faint_marks, 20u);  // the blush's and the sleeve's hatching (measured 28 lines)
  EXPECT_LT(kid.methods[0].scores.chamfer_to_truth, 0.25);  // the marks lie on the visible truth
  const VectorizationComparison jostc =
      compare_vectorization(test::data_dir() / "jostc/clean/raster/4-0.png", test::data_dir() / "jostc/clean/svg/4-0.svg");
  EXPECT_EQ(jostc.report->faint_marks, 0u);
  EXPECT_LT(jostc.ink[0].scores.redraw_chamfer, 7.2);
  EXPECT_GT(jostc.ink[0].scores.iou, 0.94);
}

TEST(VectorizeQuality, OnThePhotographedSketchTheRedrawIsScoredAgainstItsMarksNotItsGreyPaper) {
  // jostc rough 30-0 is a photograph: its paper is grey (about 60 % of white) and grainy, so
  // against the scan itself every pixel is ink and every method scores in the thousands
  // (measured: celkit 4962, the ink mask 4980). Against the scan's marks on white the figures
  // part: celkit 2.50, the plain skeleton 3.83, potrace 2.63, the ink mask 2.58. On kid frame 0,
  // a render on white, the two scores are one (0.442).
  const VectorizationComparison photo = compare_vectorization(test::data_dir() / "jostc/rough/raster/30-0.png",
                                                              test::data_dir() / "jostc/rough/svg/30-0.svg");
  ASSERT_EQ(photo.ink.size(), 4u);
  EXPECT_GT(photo.ink[3].scores.redraw_chamfer, 1000);  // the grey paper, all ink to the raw score
  EXPECT_LT(photo.ink[0].scores.redraw_marks_chamfer, 2.7);
  EXPECT_LT(photo.ink[0].scores.redraw_marks_chamfer, photo.ink[2].scores.redraw_marks_chamfer);
  EXPECT_GT(photo.ink[0].scores.iou, 0.80);
  const VectorizationComparison render = compare_vectorization(test::data_dir() / "kid/lineart/frame_0000.png",
                                                               test::data_dir() / "kid/vector_gt/frame_0000_centerlines.svg");
  EXPECT_NEAR(render.ink[0].scores.redraw_marks_chamfer, render.ink[0].scores.redraw_chamfer, 1e-9);
}

TEST(VectorizeQuality, LinePurityIsTheShareOfEachLineOnItsOwnTrueStroke) {
  // The truth: two lines crossing at (50, 50). A graph of four strokes from the crossing, chained
  // straight through it, follows them (purity 1); chained round the corners, each line has half
  // its length on each true line (purity 1/2).
  VectorTruth truth;
  for (const auto& [a, b] : {std::pair{cv::Point2d(10, 50), cv::Point2d(90, 50)}, {cv::Point2d(50, 10), cv::Point2d(50, 90)}}) {
    std::vector<cv::Point2d> line;
    for (double t = 0; t <= 1.0001; t += 0.005) line.push_back((1 - t) * a + t * b);
    truth.polylines.push_back(line);
  }
  truth.strokes = 2;
  StrokeGraph g;
  g.width = g.height = 100;
  g.nodes.push_back({0, {50, 50}, {}});
  const cv::Point2d tips[] = {{90, 50}, {50, 90}, {10, 50}, {50, 10}};
  for (int k = 0; k < 4; ++k) {
    g.nodes.push_back({k + 1, tips[k], {}});
    g.strokes.push_back({k, 0, k + 1, {{{50, 50}, 2}, {tips[k], 2}}});
  }
  g.order_strokes_ccw();
  g.chains = {{0, {0, 2}}, {1, {1, 3}}};
  EXPECT_NEAR(score_vectorization(g, truth).line_purity, 1.0, 0.02);
  g.chains = {{0, {0, 1}}, {1, {2, 3}}};
  EXPECT_NEAR(score_vectorization(g, truth).line_purity, 0.5, 0.03);
}

TEST(VectorizeQuality, TrueJunctionsAreWhereThreeBranchesMeetNotWhereTheSvgsPathsTouch) {
  // An SVG's paths touch where the artist lifted the pen: a line drawn in two pieces end to end,
  // a short stroke drawn over a longer one. Neither is a junction (two branches). A T (three)
  // and an X (four) are. viewBox 100 onto 100 x 100 px: the SVG's (50, 50) is the pixel centre
  // (49.5, 49.5).
  const auto dir = test::scratch_dir("true_junctions");
  std::ofstream(dir / "truth.svg") << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">)"
                                   << R"(<path d="M10 10 L40 10"/><path d="M40 10 L70 12"/>)"      // joined end to end
                                   << R"(<path d="M10 30 L90 30"/><path d="M30 30 L45 30"/>)"      // drawn over itself
                                   << R"(<path d="M10 50 L90 50"/><path d="M50 50 L50 70"/>)"      // a T at (50, 50)
                                   << R"(<path d="M10 80 L40 95"/><path d="M10 95 L40 80"/></svg>)";  // an X at (25, 87.5)
  const VectorTruth truth = read_vector_truth(dir / "truth.svg", {100, 100});
  ASSERT_EQ(truth.junctions.size(), 2u);
  std::vector<cv::Point2d> found = truth.junctions;
  std::sort(found.begin(), found.end(), [](cv::Point2d a, cv::Point2d b) { return a.y < b.y; });
  EXPECT_LT(cv::norm(found[0] - cv::Point2d(49.5, 49.5)), 0.1);
  EXPECT_LT(cv::norm(found[1] - cv::Point2d(24.5, 87)), 0.1);
  // The join and the overdraw leave no free end either: the free ends are the lines' own.
  EXPECT_EQ(truth.ends.size(), 2u + 2u + 3u + 4u);
}

TEST(VectorizeQuality, TrueJunctionsAndEndsAreTheDrawingsWhereverThePenLifted) {
  // Three drawings of one path each (viewBox 100 onto 100 x 100 px, so the SVG's (x, y) is the
  // pixel (x - 0.5, y - 0.5)):
  // - a spur drawn out and back: along y = 20 to (80, 20), back over itself to (50, 20), then
  //   down. The drawing is a T at (50, 20) with a free end at the fold (80, 20).
  // - a line ending on itself: along y = 50 to (90, 50), round a box and back up onto (50, 50).
  //   A T at (50, 50) and one free end, (10, 50).
  // - a closed loop drawn as an open path: no end, no junction.
  const auto dir = test::scratch_dir("true_folds");
  std::ofstream(dir / "truth.svg") << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">)"
                                   << R"(<path d="M10 20 L80 20 L50 20 L50 40"/>)"
                                   << R"(<path d="M10 50 L90 50 L90 70 L50 70 L50 50"/>)"
                                   << R"(<path d="M20 80 L40 80 L40 95 L20 95 L20 80"/></svg>)";
  // The ink's line width says where the passes part: where the return is one width off the
  // first pass. The return turns straight down, so that is 3 px below the bar, midway 1.5 px.
  const VectorTruth truth = read_vector_truth(dir / "truth.svg", {100, 100}, {}, 3.0);
  ASSERT_EQ(truth.junctions.size(), 2u);
  std::vector<cv::Point2d> junctions = truth.junctions, ends = truth.ends;
  const auto by_y = [](cv::Point2d a, cv::Point2d b) { return a.y < b.y; };
  std::sort(junctions.begin(), junctions.end(), by_y), std::sort(ends.begin(), ends.end(), by_y);
  EXPECT_LT(cv::norm(junctions[0] - cv::Point2d(49.5, 21.0)), 0.6);  // the parting, sampled every 0.5 px
  EXPECT_LT(cv::norm(junctions[1] - cv::Point2d(49.5, 49.5)), 0.1);
  ASSERT_EQ(ends.size(), 4u);  // the spur's path: (10, 20), the fold, (50, 40); the box's (10, 50)
  EXPECT_LT(cv::norm(ends[0] - cv::Point2d(9.5, 19.5)), 0.1);
  EXPECT_LT(cv::norm(ends[1] - cv::Point2d(79.5, 19.5)), 0.1);
  EXPECT_LT(cv::norm(ends[2] - cv::Point2d(49.5, 39.5)), 0.1);
  EXPECT_LT(cv::norm(ends[3] - cv::Point2d(9.5, 49.5)), 0.1);
}

TEST(VectorizeQuality, AStrokeEndingTangentiallyOnALineMakesAJunctionWhereItPartsFromIt) {
  // A stroke that ends on a line running along it shows only two branches at its end, but the
  // drawing shows a Y where its ink parts from the line's: that is the junction, as at a fold.
  // The stroke leaves y = 50 at 10 degrees from (50, 50) and parts from it (3 px, one width)
  // near x = 67, midway 1.5 px off the line. Two lines drawn end over end along y = 80, 20 px
  // over each other, part nowhere: one line in the drawing. viewBox 100 onto 100 x 100 px.
  const auto dir = test::scratch_dir("tangent_parting");
  std::ofstream(dir / "truth.svg") << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">)"
                                   << R"(<path d="M10 50 L90 50"/><path d="M50 50 L70 53.5 L90 70"/>)"
                                   << R"(<path d="M10 80 L60 80"/><path d="M40 80 L90 80"/></svg>)";
  const VectorTruth truth = read_vector_truth(dir / "truth.svg", {100, 100}, {}, 3.0);
  ASSERT_EQ(truth.junctions.size(), 1u);
  EXPECT_NEAR(truth.junctions[0].x, 66.7, 0.6);  // sampled every 0.5 px
  EXPECT_NEAR(truth.junctions[0].y, 51.0, 0.1);
  EXPECT_EQ(truth.ends.size(), 2u + 1u + 2u);  // the line's, the stroke's far end, the two lines'
}

TEST(VectorizeQuality, PointsMatchOneToOneNearestPairFirst) {
  const PointMatch m = match_points({{0, 0}, {1.5, 0}, {40, 40}}, {{1, 0}, {20, 20}}, 3.0);
  EXPECT_EQ(m.predicted, (std::vector<bool>{false, true, false}));  // (1.5, 0) is the nearer
  EXPECT_EQ(m.truth, (std::vector<bool>{true, false}));
  EXPECT_EQ(m.precision_recall(), (std::pair<double, double>{1.0 / 3, 0.5}));
  EXPECT_EQ(match_points({}, {{1, 0}}, 3.0).precision_recall(), (std::pair<double, double>{1.0, 0.0}));
}

TEST(VectorizeQuality, TheOverlayRingsTheTruesPointsFoundAndMissed) {
  // A T drawn 3 px wide; the truth has it and an X that is not drawn at all. The T's junction is
  // found (a green ring on it), the X's is missed (an orange ring), and nothing is ringed red.
  const auto dir = test::scratch_dir("vectorization_overlay");
  cv::Mat scan(100, 100, CV_8UC1, cv::Scalar(255));
  cv::line(scan, {10, 50}, {90, 50}, cv::Scalar(0), 3);
  cv::line(scan, {50, 50}, {50, 90}, cv::Scalar(0), 3);
  write_image(dir / "t.png", scan);
  std::ofstream(dir / "truth.svg") << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">)"
                                   << R"(<path d="M10.5 50.5 L90.5 50.5"/><path d="M50.5 50.5 L50.5 90.5"/>)"
                                   << R"(<path d="M10 10 L30 30"/><path d="M10 30 L30 10"/></svg>)";
  const VectorizationComparison c = compare_vectorization(dir / "t.png", dir / "truth.svg");
  const cv::Mat picture = vectorization_overlay(scan, c);
  ASSERT_EQ(picture.type(), CV_8UC3);
  // Pixels within 6 px of `centre` that are mostly `colour` (the rings are antialiased).
  const auto ringed = [&](cv::Point centre, cv::Vec3d colour) {
    int count = 0;
    for (int y = centre.y - 6; y <= centre.y + 6; ++y)
      for (int x = centre.x - 6; x <= centre.x + 6; ++x) {
        const cv::Vec3d p = picture.at<cv::Vec3b>(y, x);
        const cv::Vec3d white(255, 255, 255);
        // p = white + a (colour - white) with a >= 0.6, and little of anything else
        const double a = (p - white).dot(colour - white) / (colour - white).dot(colour - white);
        count += a >= 0.6 && cv::norm(p - (white + a * (colour - white))) < 40;
      }
    return count;
  };
  const cv::Vec3d found(20, 160, 60), missed(255, 140, 0), wrong(220, 30, 30);
  EXPECT_GT(ringed({50, 50}, found), 4);
  EXPECT_EQ(ringed({50, 50}, missed), 0);
  EXPECT_GT(ringed({20, 20}, missed), 4);
  EXPECT_EQ(ringed({50, 50}, wrong), 0);
}

TEST(VectorizeQuality, RoughKeysConsolidateIntoTheLinesTheyMean) {
  // Measured, consolidated by default (auto) / kept as drawn (--consolidate off):
  //   20-0  Chamfer 1.728 to truth, 1.233 from it; 80 / 175 lines for 44 (1.82 / 3.98)
  //   24-0  Chamfer 1.163, 1.178; 45 / 98 lines for 43 (1.05 / 2.28)
  //   30-0  Chamfer 1.777, 1.985; 25 / 105 lines for 14 (1.79 / 7.5) (pencil on grey paper; its
  //         SVG's paths are scaled by their matrix() about 1 %, and flattened since at 0.5 units
  //         after it rather than before: 1.776, 1.957 then)
  // The bundle's centre line lies off some single passes of the truth (Chamfer from the truth
  // grows on 20-0 and 24-0), and hatching the clean drawing leaves out stays (to the truth).
  struct Rough {
    const char* key;
    double chamfer_to, chamfer_from, line_ratio;  // consolidated, within 0.02 (px) and 0.05
  };
  for (const Rough& c : {Rough{"20-0", 1.728, 1.233, 1.82}, Rough{"24-0", 1.163, 1.178, 1.05}, Rough{"30-0", 1.777, 1.985, 1.79}}) {
    const std::string scan = std::string("jostc/rough/raster/") + c.key + ".png";
    const cv::Mat ink = vectorize::ink_mask(read_image(test::data_dir() / scan));
    const VectorTruth truth = read_vector_truth(test::data_dir() / (std::string("jostc/rough/svg/") + c.key + ".svg"), ink.size());
    vectorize::VectorizeReport report;
    const VectorScores ours = score_vectorization(vectorize::vectorize_ink(ink, {}, &report), truth);
    vectorize::VectorizeOptions as_drawn;
    as_drawn.consolidate.mode = vectorize::Consolidate::Off;
    const VectorScores sketchy = score_vectorization(vectorize::vectorize_ink(ink, as_drawn), truth);
    std::printf("rough %s: chamfer %.3f / %.3f px, %zu lines for %zu (%.2f); as drawn %zu lines\n", c.key,
                ours.chamfer_to_truth, ours.chamfer_from_truth, ours.lines, ours.truth_strokes, ours.line_ratio(), sketchy.lines);
    EXPECT_TRUE(report.consolidated) << c.key;
    EXPECT_LE(ours.chamfer_to_truth, c.chamfer_to + 0.02) << c.key;
    EXPECT_LE(ours.chamfer_from_truth, c.chamfer_from + 0.02) << c.key;
    EXPECT_LE(ours.line_ratio(), c.line_ratio + 0.05) << c.key;
    EXPECT_LE(ours.line_ratio(), 2.0) << c.key;  // the issue's target for rough keys
    EXPECT_LT(2 * ours.lines, sketchy.lines) << c.key;
  }
}

}  // namespace
}  // namespace celkit::pipeline
