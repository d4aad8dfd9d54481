#include <celkit/core/nearest_points.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <celkit/core/error.h>

namespace celkit {
namespace {

// Grid points 1 px apart, queried at the cells' centres and midpoints: every query has two or
// four equally near points.
std::vector<cv::Point2d> grid(int side) {
  std::vector<cv::Point2d> points;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) points.emplace_back(x, y);
  return points;
}

std::vector<cv::Point2d> tied_queries(int side) {
  std::vector<cv::Point2d> queries;
  for (int y = 0; y + 1 < side; ++y)
    for (int x = 0; x + 1 < side; ++x) queries.emplace_back(x + 0.5, y + 0.5), queries.emplace_back(x + 0.5, y);
  return queries;
}

TEST(NearestPoints, EveryHitIsANearestPointByBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 100);
  std::vector<cv::Point2d> points(500), queries(300);
  for (auto& p : points) p.x = u(rng), p.y = u(rng);
  for (auto& q : queries) q.x = u(rng), q.y = u(rng);
  const auto hits = NearestPoints(points).nearest(queries);
  ASSERT_EQ(hits.size(), queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : points) best = std::min(best, cv::norm(p - queries[i]));
    EXPECT_NEAR(hits[i].distance, best, 1e-4) << i;
    EXPECT_NEAR(cv::norm(points[hits[i].index] - queries[i]), best, 1e-4) << i;
  }
  EXPECT_THROW(NearestPoints({}), InputError);
}

TEST(NearestPoints, TiesAreBrokenTheSameWayWhateverRanBefore) {
  const auto points = grid(12), queries = tied_queries(12);
  const auto first = NearestPoints(points).nearest(queries);
  for (int k = 0; k < 1000; ++k) static_cast<void>(std::rand());  // what other code does to std::rand's state
  const auto second = NearestPoints(points).nearest(queries);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    EXPECT_EQ(first[i].index, second[i].index) << i;
    EXPECT_NEAR(first[i].distance, i % 2 ? 0.5 : std::sqrt(0.5), 1e-6) << i;
  }
}

}  // namespace
}  // namespace celkit
