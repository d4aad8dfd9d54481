#include <celkit/core/stroke_graph.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <fstream>

#include <gtest/gtest.h>

#include <celkit/core/error.h>
#include "support/test_support.h"

namespace celkit {
namespace {

// A plus sign: node 0 in the middle, strokes to the east (0), north (1, y up the screen), west (2)
// and south (3), each ending at its own node.
StrokeGraph plus_sign() {
  StrokeGraph g;
  g.width = 100, g.height = 100;
  g.nodes.push_back({0, {50, 50}, {}});
  const cv::Point2d ends[] = {{90, 50}, {50, 10}, {10, 50}, {50, 90}};
  for (int k = 0; k < 4; ++k) {
    g.nodes.push_back({k + 1, ends[k], {}});
    Stroke s{k, 0, k + 1, {}};
    for (int i = 0; i <= 8; ++i) s.points.push_back({cv::Point2d(50, 50) + (ends[k] - cv::Point2d(50, 50)) * (i / 8.0), 2.0 + i * 0.1});
    g.strokes.push_back(s);
  }
  g.order_strokes_ccw();
  return g;
}

// True if `order` is a cyclic rotation of `expected`.
bool same_cycle(std::vector<int> order, const std::vector<int>& expected) {
  for (std::size_t r = 0; r < order.size(); ++r) {
    if (order == expected) return true;
    std::rotate(order.begin(), order.begin() + 1, order.end());
  }
  return false;
}

TEST(StrokeGraph, StrokesAroundANodeRunCounterClockwiseOnScreen) {
  const StrokeGraph g = plus_sign();
  // East, north (up on screen), west, south is counter-clockwise as a viewer sees it.
  EXPECT_TRUE(same_cycle(g.node(0).strokes, {0, 1, 2, 3}));
  EXPECT_FALSE(same_cycle(g.node(0).strokes, {0, 3, 2, 1}));
  EXPECT_EQ(g.node(3).strokes, std::vector<int>{2});
  EXPECT_NO_THROW(g.validate());
}

TEST(StrokeGraph, JsonRoundTripKeepsEverything) {
  const auto dir = test::scratch_dir("stroke_graph");
  const StrokeGraph g = plus_sign();
  write_stroke_graph(dir / "g.json", g);
  const StrokeGraph back = read_stroke_graph(dir / "g.json");
  ASSERT_EQ(back.strokes.size(), 4u);
  EXPECT_EQ(back.node(0).strokes, g.node(0).strokes);
  for (std::size_t k = 0; k < 4; ++k) {
    ASSERT_EQ(back.strokes[k].points.size(), g.strokes[k].points.size());
    for (std::size_t i = 0; i < g.strokes[k].points.size(); ++i) {
      EXPECT_EQ(back.strokes[k].points[i].position, g.strokes[k].points[i].position);
      EXPECT_EQ(back.strokes[k].points[i].thickness, g.strokes[k].points[i].thickness);
    }
  }
}

TEST(StrokeGraph, AppearanceRoundTripsAndIsWrittenOnlyWhenSet) {
  const auto dir = test::scratch_dir("stroke_graph_look");
  StrokeGraph g = plus_sign();
  write_stroke_graph(dir / "plain.json", g);
  EXPECT_EQ(read_stroke_graph(dir / "plain.json").appearance, LineAppearance{});
  std::ifstream plain(dir / "plain.json");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(plain), {}).find("appearance"), std::string::npos);
  g.appearance = {0.55, 0.75};
  write_stroke_graph(dir / "grey.json", g);
  EXPECT_EQ(read_stroke_graph(dir / "grey.json").appearance, (LineAppearance{0.55, 0.75}));
  const std::string svg = stroke_graph_svg(g);  // the same look: grey 115 (0.45 of white), blurred
  EXPECT_NE(svg.find("fill=\"#737373\""), std::string::npos) << svg.substr(0, 300);
  EXPECT_NE(svg.find("<feGaussianBlur stdDeviation=\"0.75\"/>"), std::string::npos);
  for (const LineAppearance bad : {LineAppearance{0, 0}, LineAppearance{1.5, 0}, LineAppearance{1, -1},
                                   LineAppearance{1, 9}, LineAppearance{std::nan(""), 0}}) {
    g.appearance = bad;
    EXPECT_THROW(g.validate(), InputError) << bad.darkness << " " << bad.edge_blur_px;
  }
}

TEST(StrokeGraph, InconsistentGraphsAreInputErrors) {
  StrokeGraph unknown_node = plus_sign();
  unknown_node.strokes[0].to = 42;
  EXPECT_THROW(unknown_node.validate(), InputError);
  StrokeGraph wrong_list = plus_sign();
  wrong_list.nodes[0].strokes.pop_back();
  EXPECT_THROW(wrong_list.validate(), InputError);
  StrokeGraph one_point = plus_sign();
  one_point.strokes[1].points.resize(1);
  EXPECT_THROW(one_point.validate(), InputError);
  StrokeGraph negative = plus_sign();
  negative.strokes[2].points[3].thickness = -1;
  EXPECT_THROW(negative.validate(), InputError);
  // The limits: 100 megapixels, coordinates and thicknesses within 1e6 px.
  StrokeGraph vast = plus_sign();
  vast.width = vast.height = 10001;
  EXPECT_THROW(vast.validate(), InputError);
  vast.width = vast.height = 10000;
  EXPECT_NO_THROW(vast.validate());
  StrokeGraph far = plus_sign();
  far.strokes[0].points[1].position.x = 2e6;
  EXPECT_THROW(far.validate(), InputError);
  StrokeGraph far_node = plus_sign();
  far_node.nodes[1].position.y = -2e6;
  EXPECT_THROW(far_node.validate(), InputError);
  StrokeGraph thick = plus_sign();
  thick.strokes[0].points[0].thickness = 2e6;
  EXPECT_THROW(thick.validate(), InputError);

  const auto dir = test::scratch_dir("stroke_graph_bad");
  std::ofstream(dir / "bad.json") << R"({"width": 10, "height": 10, "nodes": [], "strokes": [{"id": 0}]})";
  try {
    read_stroke_graph(dir / "bad.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
  }
}

TEST(StrokeGraph, SvgDrawsEachStrokeAsAFilledOutlineWithRoundEnds) {
  const std::string svg = stroke_graph_svg(plus_sign());
  std::size_t paths = 0, circles = 0;
  for (std::size_t at = 0; (at = svg.find("<path", at)) != std::string::npos; ++at) ++paths;
  for (std::size_t at = 0; (at = svg.find("<circle", at)) != std::string::npos; ++at) ++circles;
  EXPECT_EQ(paths, 4u);
  EXPECT_EQ(circles, 8u);
  // The east stroke's outline starts 1 px to one side of its first vertex (thickness 2) and comes
  // back on the other side.
  const std::size_t start = svg.find("id=\"stroke-0\" d=\"M50 51 L");
  ASSERT_NE(start, std::string::npos) << svg.substr(0, 400);
  EXPECT_NE(svg.find("L50 49 Z", start), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("<g id=\"line-"), std::string::npos);  // no chains, no lines
}

TEST(StrokeGraph, SvgGroupsEachChainsStrokesAsOneLine) {
  // East and west chained through the centre, north alone: one line of two strokes, in the
  // chain's order, and one stroke on its own; every stroke drawn once.
  StrokeGraph g = plus_sign();
  g.strokes.erase(g.strokes.begin() + 3);
  g.chains = {{7, {2, 0}}};
  const std::string svg = stroke_graph_svg(g);
  const std::size_t line = svg.find("<g id=\"line-7\">"), end = svg.find("</g>", line);
  ASSERT_NE(line, std::string::npos) << svg;
  const std::size_t west = svg.find("id=\"stroke-2\"", line), east = svg.find("id=\"stroke-0\"", line);
  EXPECT_LT(west, east);
  EXPECT_LT(east, end);
  const std::size_t north = svg.find("id=\"stroke-1\"");
  EXPECT_GT(north, end);
  std::size_t paths = 0;
  for (std::size_t at = 0; (at = svg.find("<path", at)) != std::string::npos; ++at) ++paths;
  EXPECT_EQ(paths, 3u);
}

}  // namespace
}  // namespace celkit
