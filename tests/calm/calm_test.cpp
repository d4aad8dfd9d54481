// Temporal noise control's parts on constructed drawings with exact or stated answers.
#include <celkit/calm/boil_centring.h>
#include <celkit/calm/create_inbetweens.h>
#include <celkit/calm/hausdorff_matching.h>
#include <celkit/calm/motion_extraction.h>
#include <celkit/calm/noise_control.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <celkit/core/error.h>

namespace celkit::calm {
namespace {

// A drawing of separate strokes on a canvas, each 2 px wide.
StrokeGraph drawing(const std::vector<Polyline>& lines, int width = 240, int height = 200) {
  StrokeGraph g;
  g.width = width, g.height = height;
  for (const Polyline& line : lines) {
    Stroke s;
    s.id = static_cast<int>(g.strokes.size());
    s.from = 2 * s.id, s.to = 2 * s.id + 1;
    for (const auto& p : line) s.points.push_back({p, 2.0});
    g.nodes.push_back({s.from, line.front(), {}});
    g.nodes.push_back({s.to, line.back(), {}});
    g.strokes.push_back(std::move(s));
  }
  g.order_strokes_ccw();
  return g;
}

Polyline arc(cv::Point2d centre, double radius, double from, double to, int n = 40) {
  Polyline out;
  for (int i = 0; i < n; ++i) {
    const double a = from + (to - from) * i / (n - 1);
    out.push_back(centre + radius * cv::Point2d(std::cos(a), std::sin(a)));
  }
  return out;
}

Polyline segment(cv::Point2d a, cv::Point2d b, int n = 30) {
  Polyline out;
  for (int i = 0; i < n; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / (n - 1)));
  return out;
}

// A face-like drawing: a head arc, two eyes, a mouth, a line below.
std::vector<Polyline> figure(cv::Point2d at) {
  return {arc(at, 50, 0.2, 2 * CV_PI - 0.2, 80), arc(at + cv::Point2d(-18, -12), 7, 0, 2 * CV_PI - 0.5),
          arc(at + cv::Point2d(18, -12), 7, 0, 2 * CV_PI - 0.5), arc(at + cv::Point2d(0, 10), 22, 0.4, CV_PI - 0.4),
          segment(at + cv::Point2d(-60, 70), at + cv::Point2d(60, 70))};
}

std::vector<Polyline> moved(std::vector<Polyline> lines, cv::Point2d by) {
  for (auto& l : lines)
    for (auto& p : l) p += by;
  return lines;
}

// The mean distance from the vertices of `g` to the nearest point of `truth`'s lines.
double mean_distance(const StrokeGraph& g, const std::vector<Polyline>& truth) {
  double sum = 0;
  int n = 0;
  for (const Stroke& s : g.strokes) {
    for (const auto& v : s.points) {
      double best = 1e9;
      for (const Polyline& line : truth) {
        double d = 0;
        nearest_position(line, v.position, &d);
        best = std::min(best, d);
      }
      sum += best, ++n;
    }
  }
  return sum / n;
}

TEST(HausdorffMatching, DirectedDistancesAndTheirProductAreExact) {
  const Polyline a{{0, 0}, {10, 0}}, b{{0, 3}, {10, 3}, {20, 3}};
  EXPECT_DOUBLE_EQ(directed_hausdorff(a, b), 3.0);
  EXPECT_DOUBLE_EQ(directed_hausdorff(b, a), std::hypot(10.0, 3.0));  // (20, 3) to (10, 0)
  EXPECT_DOUBLE_EQ(correspondence_measure(a, b), 3.0 * std::hypot(10.0, 3.0));
  EXPECT_DOUBLE_EQ(correspondence_measure(a, a), 0.0);
}

TEST(HausdorffMatching, EachStrokeFindsItsOwnAndAShortStrokeTheStretchOfALongOneBesideIt) {
  const StrokeGraph one = drawing(figure({120, 100}));
  const StrokeGraph two = drawing(moved(figure({120, 100}), {1.5, -1}));
  const auto pairs = match_strokes(one, two);
  ASSERT_EQ(pairs.size(), one.strokes.size());
  for (const auto& c : pairs) {
    EXPECT_EQ(c.a, c.b);
    EXPECT_LT(c.b_from, c.b_to);  // same direction
    EXPECT_LT(std::sqrt(c.measure), 2.0);
  }
  // A stroke along the middle third of a long one, 1 px off: it corresponds to that third,
  // from vertex 10 to vertex 20 of the 31 (positions along the long stroke).
  const StrokeGraph short_one = drawing({segment({110, 101}, {120, 101}, 11)});
  const StrokeGraph long_one = drawing({segment({100, 100}, {130, 100}, 31)});
  const auto stretch = match_strokes(short_one, long_one);
  ASSERT_EQ(stretch.size(), 1u);
  EXPECT_NEAR(stretch[0].b_from, 10.0, 1e-9);
  EXPECT_NEAR(stretch[0].b_to, 20.0, 1e-9);
  EXPECT_NEAR(std::sqrt(stretch[0].measure), 1.0, 1e-9);
  // Too far apart to be one line: no correspondence.
  EXPECT_TRUE(match_strokes(short_one, drawing({segment({110, 140}, {120, 140}, 11)})).empty());
}

TEST(MotionExtraction, RecoversATranslationOfTheStrokesWithinAFifthOfAPixel) {
  const cv::Point2d shift(4, -3);
  const StrokeGraph one = drawing(figure({120, 100})), two = drawing(moved(figure({120, 100}), shift));
  const MotionField motion = extract_motion(one, two);
  double error = 0;
  int n = 0;
  for (const Stroke& s : one.strokes)
    for (const auto& v : s.points) error += cv::norm(motion(v.position) - (v.position + shift)), ++n;
  EXPECT_LT(error / n, 0.2);
  EXPECT_THROW(extract_motion(one, drawing(figure({120, 100}), 200, 200)), InputError);
}

TEST(MotionExtraction, APinHoldsExactlyAndLeavesTheFieldFarFromItAlone) {
  const StrokeGraph one = drawing(figure({120, 100})), two = drawing(moved(figure({120, 100}), {4, -3}));
  const MotionField free = extract_motion(one, two);
  MotionOptions pinned;
  pinned.pins = {{{100, 90}, {110, 95}}, {{140, 90}, {141, 87}}};  // the first against the motion
  pinned.pin_radius = 10;
  const MotionField held = extract_motion(one, two, pinned);
  for (const MotionPin& p : pinned.pins) EXPECT_LT(cv::norm(held(p.from) - p.to), 0.01);
  EXPECT_LT(cv::norm(held({60, 180}) - free({60, 180})), 0.01);  // 9 sigmas from the pins
}

TEST(CreateInbetweens, IdenticalFramesComeBackAndATranslationIsFollowedHalfway) {
  const auto lines = figure({120, 100});
  const StrokeGraph one = drawing(lines);
  const CreateInbetweens same(one, one);
  for (double t : {0.0, 0.5, 1.0}) EXPECT_LT(mean_distance(same.at(t), lines), 0.05) << t;
  const cv::Point2d shift(6, 2);
  const CreateInbetweens moving(one, drawing(moved(lines, shift)));
  EXPECT_EQ(moving.correspondences().size(), one.strokes.size());
  EXPECT_LT(mean_distance(moving.at(0.5), moved(lines, 0.5 * shift)), 0.1);
  EXPECT_LT(mean_distance(moving.at(1.0), moved(lines, shift)), 0.05);
}

TEST(CreateInbetweens, AStrokeWithoutACounterpartShrinksAwayInsteadOfPopping) {
  auto lines = figure({120, 100});
  const StrokeGraph one = drawing(lines);
  lines.push_back(segment({20, 20}, {50, 20}));  // only in frame 2
  const CreateInbetweens growing(one, drawing(lines));
  const auto longest_near = [](const StrokeGraph& g) {  // the drawn length of the new stroke
    double length = 0;
    for (const Stroke& s : g.strokes)
      if (s.points.front().position.y < 30) length += arc_length(stroke_polyline(s));
    return length;
  };
  EXPECT_EQ(longest_near(growing.at(0)), 0.0);
  // t of its vertices are drawn; the motion field, which frame 1 has nothing to register here,
  // pulls them together a little besides (measured 6.6 px and 21.5 px).
  EXPECT_NEAR(longest_near(growing.at(0.25)), 0.25 * 30, 1.5);
  EXPECT_NEAR(longest_near(growing.at(0.75)), 0.75 * 30, 1.5);
  EXPECT_NEAR(longest_near(growing.at(1)), 30, 1e-9);
}

// Frame 1 draws the first half of a line that frame 2 draws whole: the half is paired with the
// stretch of frame 2's line beside it, and only the rest of that line grows. So at t = 1 the line
// is drawn once, 100 px of ink, not the whole line again over the paired half.
double drawn_length(const StrokeGraph& g) {
  double length = 0;
  for (const Stroke& s : g.strokes) length += arc_length(stroke_polyline(s));
  return length;
}

TEST(CreateInbetweens, AStrokeMatchedInPartGrowsOnlyItsRemainder) {
  const StrokeGraph half = drawing({segment({60, 100}, {110, 100}, 26)});
  const StrokeGraph whole = drawing({segment({60, 100}, {160, 100}, 51)});
  const CreateInbetweens tween(half, whole);
  ASSERT_EQ(tween.correspondences().size(), 1u);
  EXPECT_NEAR(drawn_length(tween.at(0)), 50, 0.5);
  EXPECT_NEAR(drawn_length(tween.at(0.5)), 75, 2.0);  // 50 paired, half of the 50 px remainder
  EXPECT_NEAR(drawn_length(tween.at(1)), 100, 0.5);
}

TEST(NoiseControl, RepresentativeFramesByWindowOrKeys) {
  EXPECT_EQ(representative_frames(8, {3, {}}), (std::vector<int>{0, 3, 6, 7}));
  EXPECT_EQ(representative_frames(8, {7, {5, 2}}), (std::vector<int>{0, 2, 5, 7}));
  EXPECT_THROW(representative_frames(8, {8, {}}), InputError);    // longer than the sequence
  EXPECT_THROW(representative_frames(8, {3, {9}}), InputError);   // not in it
}

TEST(NoiseControl, ASequenceWithNoNoiseComesBackUnchangedAtEveryReduction) {
  const auto lines = figure({120, 100});
  const NoiseControl control(std::vector<StrokeGraph>(6, drawing(lines)), {{3, {}}, Timing::even, {}});
  for (std::size_t i = 0; i < control.size(); ++i)
    for (double r : {0.0, 0.5, 1.0}) EXPECT_LT(mean_distance(control.at(i, r), lines), 0.05) << i << " " << r;
  EXPECT_THROW(control.at(0, 1.5), InputError);
}

// A drawing moving 3 px a frame, each frame's strokes jittered by their own offset of up to
// 1.5 px: at 100 % the inbetween frames lie on the rigid motion closer than the input does
// (the representative frames 0 and 7 centred on their boil, boil_centring.h).
TEST(NoiseControl, JitterOnARigidMotionIsReducedOntoTheMotion) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-1.5, 1.5);
  std::vector<StrokeGraph> frames;
  std::vector<std::vector<Polyline>> truth;
  for (int i = 0; i < 8; ++i) {
    truth.push_back(figure({80.0 + 3 * i, 100}));
    std::vector<Polyline> noisy = truth.back();
    for (auto& line : noisy) line = moved({line}, {jitter(random), jitter(random)})[0];
    frames.push_back(drawing(noisy));
  }
  const NoiseControl control(frames, {{7, {}}, Timing::even, {}});
  double input = 0, calmed = 0;
  for (int i = 1; i < 7; ++i) input += mean_distance(frames[i], truth[i]) / 6, calmed += mean_distance(control.at(i, 1), truth[i]) / 6;
  EXPECT_GT(input, 0.5);            // measured 0.65 px
  EXPECT_LT(calmed, 0.5 * input);   // measured 0.21 px, 0.32 of it (0.41 px with centring off)
}

TEST(BoilCentring, TheWindowSlidesInsideTheSequence) {
  EXPECT_EQ(centring_window(61, 30, 7), (std::pair{23, 37}));
  EXPECT_EQ(centring_window(61, 0, 7), (std::pair{0, 14}));
  EXPECT_EQ(centring_window(61, 60, 7), (std::pair{46, 60}));
  EXPECT_EQ(centring_window(61, 56, 7), (std::pair{46, 60}));
  EXPECT_EQ(centring_window(8, 3, 7), (std::pair{0, 7}));  // shorter than the window: all of it
}

TEST(BoilCentring, TheWeightsAreTheMeanInASymmetricWindowAndReproduceALine) {
  for (double c : centring_weights({-2, -1, 0, 1, 2})) EXPECT_NEAR(c, 0.2, 1e-12);
  const std::vector<double> taus{0, 1, 2, 3};
  const std::vector<double> c = centring_weights(taus);
  double on_line = 0;
  for (std::size_t j = 0; j < taus.size(); ++j) on_line += c[j] * (1.5 - 0.25 * taus[j]);
  EXPECT_NEAR(on_line, 1.5, 1e-12);  // a line's value at tau = 0, from one side
  EXPECT_THROW(centring_weights({0, 0}), InputError);
}

// The figure moving 3 px a frame, each frame displaced as a whole by its own offset o_j. The
// displacement from frame k to frame j is 3 (j - k) + o_j - o_k, whose line has the value
// sum_j c_j o_j - o_k at tau = 0: frame k centred is the clean figure moved by sum_j c_j o_j.
TEST(BoilCentring, AFrameIsCarriedOffItsOwnNoiseOntoTheFittedMotion) {
  const std::vector<cv::Point2d> offsets{{1.5, -1.0}, {-1.2, 1.1}, {0.8, 0.9}, {-1.4, -0.6}, {0.6, -1.3},
                                         {-0.4, 1.4}, {1.3, 0.3}, {-1.1, -0.8}, {0.2, 1.2}};
  std::vector<StrokeGraph> frames;
  for (std::size_t j = 0; j < offsets.size(); ++j)
    frames.push_back(drawing(moved(figure({80.0 + 3 * j, 100}), offsets[j])));
  for (const int k : {0, 4}) {  // one-sided and symmetric windows
    const auto [first, last] = centring_window(static_cast<int>(frames.size()), k, 4);
    std::vector<double> taus;
    for (int j = first; j <= last; ++j) taus.push_back(j - k);
    const std::vector<double> c = centring_weights(taus);
    cv::Point2d expected(0, 0);
    for (int j = first; j <= last; ++j) expected += c[j - first] * offsets[j];
    const auto clean = moved(figure({80.0 + 3 * k, 100}), expected);
    EXPECT_GT(mean_distance(frames[k], clean), 0.8) << k;                   // measured 0.95, 1.09 px
    EXPECT_LT(mean_distance(centre_on_boil(frames, k, 4), clean), 0.1) << k;  // measured 0.004-0.005 px
  }
  EXPECT_LT(mean_distance(centre_on_boil(frames, 4, 0), moved(figure({92, 100}), offsets[4])), 1e-9);  // radius 0: as drawn
}

// A still figure whose every stroke has its own offset in every frame, 1.2 px in a direction
// that turns with the stroke and the frame: the smooth motion field cannot follow each stroke,
// the snap onto frame j's strokes does. Frame 4 centred over all 9 frames has each stroke at its
// clean place moved by the mean of its offsets.
TEST(BoilCentring, EachStrokesOwnOffsetIsFollowedBySnappingOntoTheOtherFramesStrokes) {
  const auto clean = figure({120, 100});
  const auto offset = [](std::size_t stroke, int frame) {
    const double angle = 2.1 * static_cast<double>(stroke) + 1.7 * frame;
    return 1.2 * cv::Point2d(std::cos(angle), std::sin(angle));
  };
  std::vector<StrokeGraph> frames;
  for (int j = 0; j < 9; ++j) {
    std::vector<Polyline> lines;
    for (std::size_t s = 0; s < clean.size(); ++s) lines.push_back(moved({clean[s]}, offset(s, j))[0]);
    frames.push_back(drawing(lines));
  }
  std::vector<Polyline> expected;
  for (std::size_t s = 0; s < clean.size(); ++s) {
    cv::Point2d mean(0, 0);
    for (int j = 0; j < 9; ++j) mean += offset(s, j) / 9.0;
    expected.push_back(moved({clean[s]}, mean)[0]);
  }
  const double input = mean_distance(frames[4], expected), field = mean_distance(centre_on_boil(frames, 4, 4, {}, 0), expected),
               snapped = mean_distance(centre_on_boil(frames, 4, 4), expected);
  EXPECT_GT(input, 0.5);             // measured 0.63 px
  EXPECT_LT(snapped, 0.5 * field);   // measured 0.017 px against the field's 0.142
  EXPECT_LT(snapped, 0.05);
}

// The line weight boils too: a still figure, 2 px wide, redrawn 3 px wide in three frames of nine
// and 1.5 px in one, but frame 4 itself heavy. Centred, every vertex takes the median of the
// widths the frames give it, the drawing's own 2 px; the heavy passes, a minority, are outliers.
TEST(BoilCentring, TheLineWeightIsTheMedianOfTheFramesNotTheHeavyPassesWeight) {
  const std::vector<double> weight{2.0, 3.0, 2.0, 1.5, 3.0, 2.0, 3.0, 2.0, 2.0};
  std::vector<StrokeGraph> frames;
  for (double w : weight) {
    StrokeGraph g = drawing(figure({120, 100}));
    for (Stroke& st : g.strokes)
      for (StrokeVertex& v : st.points) v.thickness = w;
    frames.push_back(std::move(g));
  }
  for (const Stroke& st : centre_on_boil(frames, 4, 4).strokes)
    for (const StrokeVertex& v : st.points) ASSERT_DOUBLE_EQ(v.thickness, 2.0);
  for (const Stroke& st : centre_on_boil(frames, 4, 0).strokes)  // radius 0: as drawn
    for (const StrokeVertex& v : st.points) ASSERT_DOUBLE_EQ(v.thickness, 3.0);
}

}  // namespace
}  // namespace celkit::calm
