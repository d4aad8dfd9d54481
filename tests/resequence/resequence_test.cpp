// The frame index, the Isomap embedding and the walk, on cases with exact answers: discs that
// slide along a line are at known Hausdorff distances, lie on a one-dimensional manifold, and
// have one smoothest walk.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <celkit/core/mask_metrics.h>
#include <celkit/resequence/frame_index.h>
#include <celkit/resequence/isomap_embedding.h>
#include <celkit/resequence/sequence_path.h>
#include <celkit/resequence/silhouette_shape.h>

namespace celkit::resequence {
namespace {

const cv::Size kFrame(400, 200);

cv::Mat disc(double x, double y, int radius = 30) {
  cv::Mat m(kFrame, CV_8U, cv::Scalar(0));
  cv::circle(m, cv::Point(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))), radius, 255, cv::FILLED);
  return m;
}

// Discs at x = 60, 60 + step, ..., in a frame of work holding them all, at full scale.
struct SlidingDiscs {
  std::vector<cv::Mat> masks;
  ShapeFrame frame;
  std::vector<SilhouetteShape> shapes;
  SlidingDiscs(int count, double step, int side = 1000) {
    for (int i = 0; i < count; ++i) masks.push_back(disc(60 + step * i, 100));
    cv::Rect bounds = cv::boundingRect(masks.front());
    for (const auto& m : masks) bounds |= cv::boundingRect(m);
    frame = shape_frame(bounds, side);
    for (const auto& m : masks) shapes.push_back(silhouette_shape(m, frame));
  }
};

TEST(SilhouetteShape, HausdorffOfADiscMovedIsTheMoveAndTheBoundNeverExceedsIt) {
  const SlidingDiscs d(6, 9);
  for (int j = 1; j < 6; ++j) {
    const double h = hausdorff(d.shapes[0], d.shapes[j], d.frame);
    EXPECT_NEAR(h, 9.0 * j, 1.0) << j;
    EXPECT_NEAR(h, hausdorff_distance(d.masks[0], d.masks[j]), 0.1) << "the same measure as core's, at full scale";
    EXPECT_LE(hausdorff_lower_bound(d.shapes[0], d.shapes[j]), h);
    EXPECT_GE(hausdorff_lower_bound(d.shapes[0], d.shapes[j]), h - 12) << "the grid is 24 x 24 over about 160 px";
  }
  EXPECT_EQ(hausdorff(d.shapes[2], d.shapes[2], d.frame), 0);
}

TEST(SilhouetteShape, AReducedScaleStaysWithinAFewOfItsPixels) {
  const SlidingDiscs d(6, 9, 40);  // about a third of full scale
  ASSERT_LT(d.frame.scale, 0.4);
  for (int j = 1; j < 6; ++j) EXPECT_NEAR(hausdorff(d.shapes[0], d.shapes[j], d.frame), 9.0 * j, 2.0 / d.frame.scale);
}

TEST(SilhouetteShape, AnEmptyMaskIsInfinitelyFarFromAnyOtherAndAtNoDistanceFromAnEmptyOne) {
  const SlidingDiscs d(2, 9);
  const SilhouetteShape empty = silhouette_shape(cv::Mat(kFrame, CV_8U, cv::Scalar(0)), d.frame);
  EXPECT_TRUE(empty.empty());
  EXPECT_TRUE(std::isinf(hausdorff(empty, d.shapes[0], d.frame)));
  EXPECT_EQ(hausdorff(empty, empty, d.frame), 0);
}

TEST(FrameIndex, NeighboursAreTheBruteForceNearestAndProvenExact) {
  const SlidingDiscs d(20, 7);
  IndexOptions options;
  options.neighbours = 3;
  const FrameIndex index = index_frames(d.shapes, d.frame, options);
  EXPECT_EQ(index.exact_frames, 20u);
  EXPECT_LT(index.exact_distances, 20u * 19u) << "the bounds spared exact distances";
  for (int i = 0; i < 20; ++i) {
    std::vector<std::pair<double, int>> all;
    for (int j = 0; j < 20; ++j)
      if (j != i) all.push_back({hausdorff(d.shapes[i], d.shapes[j], d.frame), j});
    std::sort(all.begin(), all.end());
    ASSERT_EQ(index.neighbours[i].size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(index.neighbours[i][k].distance, all[k].first) << i << " " << k;
  }
}

TEST(FrameIndex, ACandidateBudgetBelowTheNeededIsReportedAsNotProven) {
  const SlidingDiscs d(12, 2);  // bounds too loose to stop early at a budget of 3
  IndexOptions options;
  options.neighbours = 3;
  options.max_candidates = 3;
  const FrameIndex index = index_frames(d.shapes, d.frame, options);
  EXPECT_LT(index.exact_frames, 12u);
  EXPECT_EQ(index.exact_distances, 12u * 3u);
}

TEST(IsomapEmbedding, DiscsSlidingAlongALineUnrollInOrderAtTheirGeodesicSpacing) {
  const SlidingDiscs d(15, 6);
  IndexOptions options;
  options.neighbours = 2;
  const NeighbourGraph graph = symmetric_graph(index_frames(d.shapes, d.frame, options));
  for (int landmarks : {15, 5}) {
    const Embedding e = isomap_embedding(graph, {landmarks});
    ASSERT_EQ(e.components, 1);
    const double direction = e.position[14].x > e.position[0].x ? 1 : -1;
    for (int i = 1; i < 15; ++i) {
      EXPECT_NEAR(direction * (e.position[i].x - e.position[i - 1].x), 6.0, 0.5) << "landmarks " << landmarks << ", " << i;
      EXPECT_NEAR(e.position[i].y, e.position[0].y, 0.5);
    }
  }
}

TEST(IsomapEmbedding, TwoGroupsFarApartAreTwoComponentsSideBySide) {
  std::vector<cv::Mat> masks;
  for (int i = 0; i < 4; ++i) masks.push_back(disc(50 + 3 * i, 100, 20));
  for (int i = 0; i < 4; ++i) masks.push_back(disc(300 + 3 * i, 100, 20));
  const ShapeFrame frame = shape_frame(cv::Rect(0, 0, kFrame.width, kFrame.height), 1000);
  std::vector<SilhouetteShape> shapes;
  for (const auto& m : masks) shapes.push_back(silhouette_shape(m, frame));
  IndexOptions options;
  options.neighbours = 2;
  const NeighbourGraph graph = symmetric_graph(index_frames(shapes, frame, options));
  const std::vector<int> component = connected_components(graph);
  EXPECT_EQ(component, (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 1}));
  const Embedding e = isomap_embedding(graph);
  EXPECT_EQ(e.components, 2);
  for (int i = 0; i < 4; ++i) EXPECT_LT(e.position[i].x, e.position[4 + i].x);
}

// A chain 0 - 1 - 2 - 3 of equal steps and a short cut 0 - 3.
NeighbourGraph chain_with_short_cut(double step, double cut) {
  FrameIndex index;
  index.neighbours = {{{1, step}, {3, cut}}, {{0, step}, {2, step}}, {{1, step}, {3, step}}, {{2, step}, {0, cut}}};
  return symmetric_graph(index);
}

TEST(SequencePath, InbetweensNeededKeepEveryStepAtTheThreshold) {
  EXPECT_EQ(inbetweens_needed(3, 3), 0);
  EXPECT_EQ(inbetweens_needed(3.01, 3), 1);
  EXPECT_EQ(inbetweens_needed(9, 3), 2);
  EXPECT_EQ(inbetweens_needed(9.5, 3), 3);
}

TEST(SequencePath, TheSmoothestWalkIsTheLeastSumOfSquaredSteps) {
  // Three steps of 2 px (12 px^2) beat a cut of 5 px (25 px^2), whatever the threshold.
  for (double threshold : {1.0, 2.0, 5.0}) {
    const std::vector<PathStep> path = find_path(chain_with_short_cut(2, 5), {0, 3}, {threshold, true, 0});
    ASSERT_EQ(path.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(path[i].frame, i);
  }
  // A cut of 5 px (25) beats three steps of 4 px (48).
  const std::vector<PathStep> cut = find_path(chain_with_short_cut(4, 5), {0, 3}, {10.0, true, 0});
  ASSERT_EQ(cut.size(), 2u);
  EXPECT_EQ(cut[1].frame, 3);
  EXPECT_DOUBLE_EQ(cut[1].jump, 5);
}

TEST(SequencePath, AWalkOfTwoFramesTakesTheCutAndCountsItsInbetweens) {
  const NeighbourGraph graph = chain_with_short_cut(2, 5);
  // Three output frames: frame 0, one inbetween, frame 3 (5 px at a 3 px threshold needs one).
  const std::vector<PathStep> path = find_path(graph, {0, 3}, {3.0, true, 3});
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path[1].frame, 3);
  EXPECT_EQ(path[1].inbetweens, 1);
  EXPECT_DOUBLE_EQ(path[1].jump, 5);
  // Two output frames cannot hold the cut's inbetween: no walk.
  EXPECT_TRUE(find_path(graph, {0, 3}, {3.0, true, 2}).empty());
  EXPECT_EQ(find_path(graph, {0, 3}, {3.0, false, 2}).size(), 2u) << "without fill the cut is one step";
}

TEST(SequencePath, WaypointsAreVisitedInOrder) {
  const NeighbourGraph graph = chain_with_short_cut(2, 5);
  const std::vector<PathStep> path = find_path(graph, {3, 0, 2}, {2.0, true, 0});
  std::vector<int> frames;
  for (const auto& s : path) frames.push_back(s.frame);
  EXPECT_EQ(frames, (std::vector<int>{3, 2, 1, 0, 1, 2}));
  const std::vector<PathStep> timed = find_path(graph, {3, 0, 2}, {2.0, true, 6});
  ASSERT_EQ(timed.size(), 6u);
  EXPECT_EQ(timed[3].frame, 0);
}

TEST(SequencePath, DisconnectedStopsHaveNoWalk) {
  FrameIndex index;
  index.neighbours = {{{1, 1}}, {{0, 1}}, {{3, 1}}, {{2, 1}}};
  EXPECT_TRUE(find_path(symmetric_graph(index), {0, 3}, {2.0, true, 0}).empty());
  EXPECT_TRUE(find_path(symmetric_graph(index), {0, 3}, {2.0, true, 8}).empty());
}

}  // namespace
}  // namespace celkit::resequence
