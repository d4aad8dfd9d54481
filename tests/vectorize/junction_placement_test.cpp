// T-junctions moved from the skeleton's branch point to where the drawn centrelines cross, on
// graphs and drawings whose answer is known.
#include <celkit/vectorize/junction_placement.h>
#include <celkit/vectorize/vectorizer.h>

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace celkit::vectorize {
namespace {

constexpr double kWidth = 4;

// A stroke from `from` through `points`, every vertex kWidth wide.
Stroke stroke(int id, int from, int to, const std::vector<cv::Point2d>& points) {
  Stroke s{id, from, to, {}};
  for (const auto& p : points) s.points.push_back({p, kWidth});
  return s;
}

// A T as a skeleton traces it: the bar along y = 0, the stem's centreline through the origin at
// `degrees` to the bar's +x side, and the node at `node` on the bar, joined to the stem's line
// from 8 px out. The bar is one chain through the node; its stroke to -x has a vertex 2 px out.
StrokeGraph traced_tee(double degrees, cv::Point2d node, double bar_turn_degrees = 0) {
  const double a = degrees * CV_PI / 180, turn = bar_turn_degrees * CV_PI / 180;
  const cv::Point2d stem(std::cos(a), std::sin(a)), left(-std::cos(turn), -std::sin(turn));
  StrokeGraph g;
  g.width = g.height = 200;
  g.nodes = {{0, node, {}}, {1, node + 40 * left, {}}, {2, {40, 0}, {}}, {3, 40 * stem, {}}};
  g.strokes.push_back(stroke(0, 0, 1, {node, node + 2 * left, node + 8 * left, node + 40 * left}));
  g.strokes.push_back(stroke(1, 0, 2, {node, {node.x + 8, 0}, {40, 0}}));
  g.strokes.push_back(stroke(2, 0, 3, {node, 8 * stem, 20 * stem, 40 * stem}));
  g.chains = {{0, {0, 1}}, {1, {2}}};
  g.order_strokes_ccw();
  return g;
}

TEST(JunctionPlacement, AnAcuteTsNodeSlidesAlongTheBarToWhereTheCentrelinesCross) {
  // At 30 degrees the skeleton's branch point lies (w / 2) cot(30) = 3.46 px into the acute side.
  const double slide = 0.5 * kWidth / std::tan(30 * CV_PI / 180);
  StrokeGraph g = traced_tee(30, {slide, 0});
  place_t_junctions(g);
  EXPECT_LT(cv::norm(g.nodes[0].position), 1e-3);
  for (const Stroke& s : g.strokes) EXPECT_LT(cv::norm(s.points.front().position), 1e-3) << "stroke " << s.id;
  // The node passed the vertex 2 px out on the -x side: it goes. The +x side keeps its vertices.
  EXPECT_EQ(g.strokes[0].points.size(), 3u);
  EXPECT_EQ(g.strokes[1].points.size(), 3u);
  EXPECT_EQ(g.strokes[2].points.size(), 4u);
  EXPECT_EQ(g.chains.size(), 2u);
}

TEST(JunctionPlacement, APerpendicularTAYAndAShallowStemStayAsTraced) {
  // A stem under 25 degrees merges with the bar for more than two widths: its node stays at the
  // parting (20 degrees would slide it (w / 2) cot(20) = 5.5 px).
  for (const auto& [degrees, turn] : {std::pair{90.0, 0.0}, {60.0, 45.0}, {20.0, 0.0}, {10.0, 0.0}}) {
    StrokeGraph g = traced_tee(degrees, {0, 0}, turn);
    place_t_junctions(g);
    EXPECT_LT(cv::norm(g.nodes[0].position), 1e-6) << degrees << " degrees, bar turning " << turn;
  }
}

TEST(JunctionPlacement, ADrawnAcuteTVectorizesWithItsJunctionNearerWhereTheLinesCross) {
  // A bar along y = 100 and a stem at 35 degrees ending on it at x = 100, both 7 px wide (OpenCV's
  // thickness 5). The thinning skeleton branches 7 px to the right of the crossing and 3 px above
  // it, further than the medial axis's (w / 2) cot(35) = 5.0 px and 2.7 px: the placement, which
  // moves the node onto the bar and 5.0 px back along it, leaves it 3.0 px from the crossing.
  cv::Mat ink(200, 240, CV_8UC1, cv::Scalar(0));
  cv::line(ink, {20, 100}, {220, 100}, cv::Scalar(255), 5);
  const double a = 35 * CV_PI / 180;
  cv::line(ink, {100, 100}, {static_cast<int>(std::lround(100 + 90 * std::cos(a))), static_cast<int>(std::lround(100 - 90 * std::sin(a)))},
           cv::Scalar(255), 5);
  const auto junctions = [](const StrokeGraph& g) {
    std::vector<cv::Point2d> out;
    for (const auto& n : g.nodes)
      if (n.is_junction()) out.push_back(n.position);
    return out;
  };
  const auto skeleton = junctions(plain_skeleton(ink)), placed = junctions(vectorize_ink(ink));
  ASSERT_EQ(skeleton.size(), 1u);
  ASSERT_EQ(placed.size(), 1u);
  const cv::Point2d crossing(100, 100);
  EXPECT_GT(cv::norm(skeleton[0] - crossing), 7.0);
  EXPECT_LT(cv::norm(placed[0] - crossing), 3.5);
  EXPECT_NEAR(placed[0].y, crossing.y, 0.6);  // on the bar's centreline
}

}  // namespace
}  // namespace celkit::vectorize
