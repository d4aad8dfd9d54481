#include <celkit/core/nearest_points.h>

#include <cmath>

#include <opencv2/flann.hpp>

#include <celkit/core/error.h>

namespace celkit {
namespace {

using Tree = cvflann::KDTreeSingleIndex<cvflann::L2_Simple<float>>;

std::vector<float> as_features(const std::vector<cv::Point2d>& points) {
  std::vector<float> out(2 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    out[2 * i] = static_cast<float>(points[i].x);
    out[2 * i + 1] = static_cast<float>(points[i].y);
  }
  return out;
}

}  // namespace

// One kd-tree split where the points spread most (FLANN's single kd-tree), not FLANN's
// randomized trees: those shuffle with std::rand, whose state every tree built before in the
// process had advanced, so which of two equally near points a query got depended on what had
// run before it (kid sketchy's neighbourhood averaging read 1.752 or 1.763 by the calm run ahead
// of it). Now the answer depends on the points alone.
struct NearestPoints::Impl {
  std::vector<float> features;  // the tree reads them while it is built
  std::unique_ptr<Tree> tree;
};

NearestPoints::NearestPoints(const std::vector<cv::Point2d>& points) : impl_(std::make_unique<Impl>()) {
  if (points.empty()) throw InputError("nearest points: no points to search");
  impl_->features = as_features(points);
  const cvflann::Matrix<float> data(impl_->features.data(), points.size(), 2);
  impl_->tree = std::make_unique<Tree>(data, cvflann::KDTreeSingleIndexParams());
  impl_->tree->buildIndex();
}

NearestPoints::~NearestPoints() = default;

std::vector<NearestPoints::Hit> NearestPoints::nearest(const std::vector<cv::Point2d>& queries) const {
  if (queries.empty()) return {};
  std::vector<float> q = as_features(queries), dist2(queries.size());
  std::vector<int> index(queries.size());
  cvflann::Matrix<float> query_matrix(q.data(), queries.size(), 2), dist_matrix(dist2.data(), queries.size(), 1);
  cvflann::Matrix<int> index_matrix(index.data(), queries.size(), 1);
  impl_->tree->knnSearch(query_matrix, index_matrix, dist_matrix, 1, cvflann::SearchParams(-1));  // exact
  std::vector<Hit> hits(queries.size());
  for (std::size_t i = 0; i < hits.size(); ++i)
    hits[i] = {static_cast<std::size_t>(index[i]), std::sqrt(static_cast<double>(dist2[i]))};
  return hits;
}

}  // namespace celkit
