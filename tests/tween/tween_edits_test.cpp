// BetweenIT's guidance (Sec. 4) on the small test drawing: seeds and removed matches, the lasso,
// salient points, trajectories, occlusion strokes and a breakdown key, and the edits file.
#include <fstream>

#include <gtest/gtest.h>

#include <celkit/core/error.h>
#include <celkit/tween/graph_edits.h>
#include <celkit/tween/segmented_tween.h>
#include <celkit/tween/tween_edits.h>
#include "support/test_support.h"
#include "tween/drawings.h"

namespace celkit::tween {
namespace {

const auto kShift = [](cv::Point2d p) { return p + cv::Point2d(12, 5); };
const auto kSame = [](cv::Point2d p) { return p; };

TEST(TweenEdits, SeedsAloneTraceOnlyTheirComponentAndRemovedStrokesStayUnmatched) {
  const StrokeGraph a = shapes::drawing(kSame), b = shapes::drawing(kShift);
  TweenEdits e;
  e.seeds = {{0, 0}};
  TweenOptions o;
  o.matching.automatic = false;
  const SegmentedTween seeded(a, b, o, e);
  EXPECT_EQ(seeded.direct().matching().matches().size(), 3u);  // the Y, not the loop
  EXPECT_FALSE(seeded.direct().matching().match_of_a(3));
  TweenEdits removed;
  removed.remove_a = {1};
  const SegmentedTween without(a, b, {}, removed);
  EXPECT_FALSE(without.direct().matching().match_of_a(1));
  EXPECT_EQ(without.direct().matching().matches().size(), 3u);
}

TEST(TweenEdits, TheLassoRestrictsMatchingToItsRegion) {
  TweenEdits e;
  e.lasso = {{90, 90}, {180, 90}, {180, 150}, {90, 150}};  // around the loop only
  const SegmentedTween t(shapes::drawing(kSame), shapes::drawing(kShift), {}, e);
  ASSERT_EQ(t.direct().matching().matches().size(), 1u);
  EXPECT_EQ(t.direct().matching().matches()[0].a, 3);
}

TEST(TweenEdits, ASalientPointSplitsTheMatchingStrokesOfBothKeys) {
  const StrokeGraph a = shapes::drawing(kSame), b = shapes::drawing(kShift);
  const cv::Point2d on_a = a.stroke(2).points[6].position;
  TweenEdits e;
  e.salient_points = {{on_a, kShift(on_a)}};
  const SegmentedTween t(a, b, {}, e);
  EXPECT_EQ(t.key_a().strokes.size(), 5u);
  EXPECT_EQ(t.direct().matching().matches().size(), 5u);
  EXPECT_THROW(SegmentedTween(a, b, {}, TweenEdits{.salient_points = {{{390, 10}, {390, 10}}}}), InputError);
}

TEST(TweenEdits, ASplitStrokeStaysInItsChainInOrder) {
  // A chain of two strokes, 0 then 1, along a line; splitting stroke 1 puts its second half
  // after it, splitting stroke 0 puts its first half (which keeps id 0) before the new one.
  StrokeGraph g;
  g.width = g.height = 100;
  g.nodes = {{0, {10, 50}, {}}, {1, {50, 50}, {}}, {2, {90, 50}, {}}};
  for (int k = 0; k < 2; ++k) {
    Stroke s{k, k, k + 1, {}};
    for (int i = 0; i <= 8; ++i) s.points.push_back({{10 + 40 * k + 5.0 * i, 50}, 2});
    g.strokes.push_back(s);
  }
  g.order_strokes_ccw();
  g.chains = {{0, {0, 1}}};
  split_stroke(g, {70, 50});  // stroke 1 -> 1 and 2
  EXPECT_EQ(g.chains[0].strokes, (std::vector<int>{0, 1, 2}));
  split_stroke(g, {30, 50});  // stroke 0 -> 0 and 3
  EXPECT_EQ(g.chains[0].strokes, (std::vector<int>{0, 3, 1, 2}));
  EXPECT_NO_THROW(g.validate());
}

TEST(TweenEdits, ANodeFollowsItsTrajectoryGuideRetrofitToItsKeys) {
  const StrokeGraph a = shapes::drawing(kSame), b = shapes::drawing(kShift);
  const cv::Point2d end = a.node(3).position;  // the free end of stroke 2
  TweenEdits e;
  // A guide drawn a little off: from near the end to near its key B place, bulging by 30 px.
  e.trajectories = {{end + cv::Point2d(1, 1), end + cv::Point2d(6, 33), kShift(end) + cv::Point2d(1, 1)}};
  const SegmentedTween t(a, b, {}, e);
  const Polyline fitted = retrofit_trajectory(e.trajectories[0], end, kShift(end));
  EXPECT_LT(cv::norm(fitted.front() - end), 1e-12);
  const StrokeGraph mid = t.at(0.5);
  const cv::Point2d reached = mid.stroke(2).points.back().position;
  // Half way along the retrofit guide by arc length.
  const double leg1 = cv::norm(fitted[1] - fitted[0]), leg2 = cv::norm(fitted[2] - fitted[1]), half = (leg1 + leg2) / 2;
  const cv::Point2d halfway = half <= leg1 ? fitted[0] + (half / leg1) * (fitted[1] - fitted[0])
                                           : fitted[1] + ((half - leg1) / leg2) * (fitted[2] - fitted[1]);
  EXPECT_LT(cv::norm(reached - halfway), 1e-9);
  EXPECT_GT(cv::norm(reached - (end + 0.5 * (kShift(end) - end))), 20.0);  // not on the straight line
}

TEST(TweenEdits, AnOcclusionStrokeIsCutWhereItCrossesAndItsHiddenPiecesAreNotDrawn) {
  StrokeGraph g = shapes::drawing(kSame);
  const std::size_t before = g.strokes.size();
  // From the loop's node across stroke 1 (the one towards (300, 260)) and beyond.
  const std::vector<int> hidden = add_occlusion_stroke(g, {{120, 120}, {300, 160}, {330, 330}}, {});
  EXPECT_GE(g.strokes.size(), before + 2);
  EXPECT_EQ(hidden.size(), (g.strokes.size() - before + 1) / 2);  // alternate, the first hidden
  g.validate();
  TweenEdits e;
  e.occlusions = {{false, {{120, 120}, {300, 160}, {330, 330}}, {}}};
  const SegmentedTween t(shapes::drawing(kSame), shapes::drawing(kShift), {}, e);
  EXPECT_EQ(t.at(0.25).strokes.size() + hidden.size(), t.key_a().strokes.size());
}

TEST(TweenEdits, StrokesMatchedThroughABreakdownPassThroughItAtItsTime) {
  const StrokeGraph a = shapes::drawing(kSame), b = shapes::drawing(kShift);
  const StrokeGraph breakdown = shapes::drawing([](cv::Point2d p) { return p + cv::Point2d(6, 40); });
  TweenEdits e;
  e.breakdown_t = 0.4;
  const SegmentedTween t(a, b, {}, e, &breakdown);
  const StrokeGraph at = t.at(0.4);
  ASSERT_EQ(at.strokes.size(), breakdown.strokes.size());
  for (const auto& s : at.strokes) {
    double nearest = 1e9;
    for (const auto& d : breakdown.strokes)
      for (const auto& v : d.points) nearest = std::min(nearest, cv::norm(v.position - s.points.front().position));
    EXPECT_LT(nearest, 1e-6);  // every inbetween stroke starts on the breakdown's drawing
  }
}

TEST(TweenEdits, TheFileIsReadAndItsFaultsNamed) {
  const auto dir = celkit::test::scratch_dir("tween_edits");
  std::ofstream(dir / "e.json") << R"({"timing": "even:2", "seeds": [[1, 2]], "remove": {"a": [4]},
    "salient_points": [{"a": [1, 2], "b": [3, 4]}], "trajectories": [[[0, 0], [5, 5]]],
    "occlusions": [{"key": "b", "points": [[0, 0], [9, 9]], "visible": [true]}],
    "breakdown": {"t": 0.5, "key": "bd.json"}})";
  const TweenEdits e = read_tween_edits(dir / "e.json");
  EXPECT_EQ(e.timing, "even:2");
  EXPECT_EQ(e.seeds.size(), 1u);
  EXPECT_EQ(e.remove_a, std::vector<int>{4});
  EXPECT_TRUE(e.occlusions.at(0).in_b);
  EXPECT_EQ(e.breakdown_key, dir / "bd.json");
  std::ofstream(dir / "bad.json") << R"({"seeds": [[1]]})";
  try {
    read_tween_edits(dir / "bad.json");
    FAIL();
  } catch (const InputError& x) {
    EXPECT_NE(std::string(x.what()).find("bad.json: seeds"), std::string::npos) << x.what();
  }
}

}  // namespace
}  // namespace celkit::tween
