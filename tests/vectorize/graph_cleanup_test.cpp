// The skeleton graph's cleanup steps on hand-made graphs with known answers: a passing node is
// dissolved into one chain, facing free ends a few pixels apart are bridged (and no others), a
// spur inside a junction's blob is pruned while a real branch stays, the two branch nodes of a
// split crossing become one four-way junction (and a rung between two lines does not, nor two
// stems ending on one line from one side), and the Y that a sharp V thins to is one line with its
// cusp at the tip.
#include <celkit/vectorize/graph_cleanup.h>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace celkit::vectorize {
namespace {

// A chain of the pixels from a to b (8-connected), between nodes `from` and `to`.
PixelChain chain(int from, int to, cv::Point a, cv::Point b) {
  PixelChain c{from, to, {}};
  cv::LineIterator line(a, b, 8);
  for (int k = 0; k < line.count; ++k, ++line) c.pixels.push_back(line.pos());
  return c;
}

// A graph from node positions and chains given as (from, to); each chain runs straight.
PixelGraph graph(const std::vector<cv::Point>& nodes, const std::vector<std::pair<int, int>>& chains) {
  PixelGraph g;
  for (const cv::Point& p : nodes) g.nodes.push_back({cv::Point2d(p)});
  for (const auto& [from, to] : chains) g.chains.push_back(chain(from, to, nodes[from], nodes[to]));
  return g;
}

// Ink drawn along the chains at `width`, for LineWidth.
cv::Mat ink_of(const PixelGraph& g, int width) {
  cv::Mat ink(100, 100, CV_8U, cv::Scalar(0));
  for (const auto& c : g.chains) cv::line(ink, c.pixels.front(), c.pixels.back(), 255, width);
  return ink;
}

std::vector<const PixelChain*> alive(const PixelGraph& g) {
  std::vector<const PixelChain*> out;
  for (const auto& c : g.chains)
    if (c.alive) out.push_back(&c);
  return out;
}

TEST(GraphCleanup, APassingNodeIsDissolvedIntoOneChain) {
  PixelGraph g = graph({{10, 10}, {30, 10}, {50, 10}}, {{0, 1}, {1, 2}});
  dissolve_passing_nodes(g);
  const auto chains = alive(g);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(std::minmax(chains[0]->from, chains[0]->to), std::minmax(0, 2));
  EXPECT_EQ(chains[0]->pixels.size(), 41u);  // every pixel from x = 10 to 50 once
  EXPECT_FALSE(g.nodes[1].alive);
}

TEST(GraphCleanup, FacingEndsAFewPixelsApartAreBridgedAndNoOthers) {
  // 0-1 and 2-3 on one line, 3 px apart end to end; 4-5 runs alongside 0-1, 3 px below it,
  // and 6-7 continues the line 10 px past 3.
  PixelGraph g = graph({{10, 10}, {30, 10}, {33, 10}, {60, 10}, {10, 13}, {30, 13}, {70, 10}, {90, 10}},
                       {{0, 1}, {2, 3}, {4, 5}, {6, 7}});
  CleanupOptions options;  // gap_px = 4
  close_gaps(g, options);
  ASSERT_EQ(g.chains.size(), 5u);
  const PixelChain& bridge = g.chains.back();
  EXPECT_EQ(std::minmax(bridge.from, bridge.to), std::minmax(1, 2));
  EXPECT_EQ(bridge.pixels.size(), 4u);
}

TEST(GraphCleanup, ASpurInsideTheJunctionsBlobIsPrunedAndABranchStays) {
  // A T of width 5 with a 2 px stub (inside the blob) and a 20 px stem.
  PixelGraph g = graph({{30, 30}, {10, 30}, {50, 30}, {30, 32}, {30, 50}}, {{0, 1}, {0, 2}, {0, 3}, {0, 4}});
  const LineWidth width(ink_of(g, 5));
  prune_spurs(g, width, CleanupOptions{});
  EXPECT_FALSE(g.chains[2].alive);
  EXPECT_FALSE(g.nodes[3].alive);
  for (int k : {0, 1, 3}) EXPECT_TRUE(g.chains[static_cast<std::size_t>(k)].alive) << "chain " << k;
  EXPECT_EQ(g.degree(0), 3);
}

TEST(GraphCleanup, TheYASharpVThinsToIsOneLineToItsTip) {
  // Arms 5 px wide from (20, 38) and (20, 62) meeting at (60, 50) (44 degrees apart), traced as
  // a Y whose arms merged at (50, 50), 10 px before the tip.
  const auto drawn = [](const std::vector<cv::Point>& nodes, const std::vector<std::pair<cv::Point, cv::Point>>& lines) {
    PixelGraph g = graph(nodes, {{0, 1}, {0, 2}, {0, 3}});
    cv::Mat ink(100, 200, CV_8U, cv::Scalar(0));
    for (const auto& [a, b] : lines) cv::line(ink, a, b, 255, 5);
    resolve_cusps(g, LineWidth(ink), CleanupOptions{});
    return g;
  };
  const PixelGraph g = drawn({{50, 50}, {20, 38}, {20, 62}, {60, 50}}, {{{20, 38}, {60, 50}}, {{20, 62}, {60, 50}}});
  EXPECT_FALSE(g.chains[2].alive);
  EXPECT_FALSE(g.nodes[0].alive);
  for (int k : {0, 1}) {
    const PixelChain& arm = g.chains[static_cast<std::size_t>(k)];
    EXPECT_EQ(arm.from, 3) << "arm " << k;  // both arms now start at the tip
    EXPECT_EQ(arm.pixels.front(), cv::Point(60, 50)) << "arm " << k;
  }
  EXPECT_EQ(g.degree(3), 2);
  // A Y whose stem runs on far past where its arms' ink would merge keeps its junction; so does
  // a T, whose stem does not run on from the arms.
  for (const cv::Point stem : {cv::Point(180, 50), cv::Point(50, 90)}) {
    const PixelGraph y = drawn({{50, 50}, {20, 38}, {20, 62}, stem},
                               {{{20, 38}, {50, 50}}, {{20, 62}, {50, 50}}, {{50, 50}, stem}});
    EXPECT_TRUE(y.chains[2].alive && y.nodes[0].alive) << stem;
  }
}

TEST(GraphCleanup, ARungBetweenTwoLinesKeepsItsTwoJunctionsAndASplitCrossingBesideItMerges) {
  // Two lines 3 px wide, 4 px apart (y = 42 and 46), joined at x = 50 by a rung from node 0 to
  // the lower line, which a third line crosses there, going on down: the skeleton split that
  // crossing into nodes 1 and 2, 2.8 px apart. The rung is the first chain, as tracing may order it.
  PixelGraph g = graph({{50, 42}, {51, 45}, {49, 47}, {20, 42}, {80, 42}, {80, 46}, {20, 46}, {50, 80}},
                       {{0, 1}, {1, 2}, {0, 3}, {0, 4}, {1, 5}, {2, 6}, {2, 7}});
  const LineWidth width(ink_of(g, 3));
  PixelGraph merged = g;
  merge_junctions(g, width, CleanupOptions{});
  EXPECT_TRUE(g.chains[0].alive);
  EXPECT_FALSE(g.chains[1].alive);
  const int crossing = g.nodes[1].alive ? 1 : 2;
  EXPECT_EQ(g.degree(0), 3);
  EXPECT_EQ(g.degree(crossing), 4);
  EXPECT_NEAR(cv::norm(g.nodes[static_cast<std::size_t>(crossing)].position - cv::Point2d(50, 46)), 0.0, 1e-12);
  // Told that no rung is drawn (a consolidated key's band), all three are one junction.
  CleanupOptions bands;
  bands.keep_rungs = false;
  merge_junctions(merged, width, bands);
  EXPECT_FALSE(merged.chains[0].alive || merged.chains[1].alive);
}

TEST(GraphCleanup, LinesConvergingAtANarrowAngleMeetInOneJunction) {
  // Lines 3 px wide fanning out from nodes 0 and 1, 4 px apart: from node 0 a line runs on to
  // the right past the chain to node 1, and through node 1 a line passes from the left; the
  // chain between them runs along those lines, within 25 degrees, not across them: no rung.
  PixelGraph g = graph({{50, 50}, {54, 51}, {20, 50}, {80, 44}, {80, 56}, {20, 46}}, {{0, 1}, {0, 2}, {0, 3}, {1, 4}, {1, 5}});
  merge_junctions(g, LineWidth(ink_of(g, 3)), CleanupOptions{});
  EXPECT_FALSE(g.chains[0].alive);
  EXPECT_EQ(g.degree(g.nodes[0].alive ? 0 : 1), 4);
}

TEST(GraphCleanup, TwoStemsEndingOnOneLineFromOneSideStayTwoTeesAndFromEitherSideMerge) {
  // A line 3 px wide along y = 50, with nodes 0 and 1 on it 4 px apart; a stem ends at each,
  // both from above, at about 60 degrees to the line: two T's, however close.
  const std::vector<std::pair<int, int>> chains{{0, 1}, {0, 2}, {1, 3}, {0, 4}, {1, 5}};
  PixelGraph fan = graph({{48, 50}, {52, 50}, {20, 50}, {80, 50}, {30, 20}, {70, 20}}, chains);
  merge_junctions(fan, LineWidth(ink_of(fan, 3)), CleanupOptions{});
  EXPECT_TRUE(fan.chains[0].alive);
  EXPECT_EQ(fan.degree(0), 3);
  EXPECT_EQ(fan.degree(1), 3);
  // The second stem from below: the two lines cross, and the skeleton's two nodes are one.
  PixelGraph cross = graph({{48, 50}, {52, 50}, {20, 50}, {80, 50}, {30, 20}, {70, 80}}, chains);
  merge_junctions(cross, LineWidth(ink_of(cross, 3)), CleanupOptions{});
  EXPECT_FALSE(cross.chains[0].alive);
  EXPECT_EQ(cross.degree(cross.nodes[0].alive ? 0 : 1), 4);
}

TEST(GraphCleanup, TheTwoBranchNodesOfASplitCrossingBecomeOneJunction) {
  // An X whose skeleton split the crossing into nodes 0 and 1, 2 px apart, each with two arms.
  PixelGraph g = graph({{50, 49}, {50, 51}, {30, 30}, {70, 30}, {30, 70}, {70, 70}},
                       {{0, 1}, {0, 2}, {0, 3}, {1, 4}, {1, 5}});
  const LineWidth width(ink_of(g, 3));
  merge_junctions(g, width, CleanupOptions{});
  EXPECT_FALSE(g.chains[0].alive);
  const int kept = g.nodes[0].alive ? 0 : 1;
  EXPECT_FALSE(g.nodes[static_cast<std::size_t>(1 - kept)].alive);
  EXPECT_EQ(g.degree(kept), 4);
  EXPECT_NEAR(cv::norm(g.nodes[static_cast<std::size_t>(kept)].position - cv::Point2d(50, 50)), 0.0, 1e-12);
}

}  // namespace
}  // namespace celkit::vectorize
