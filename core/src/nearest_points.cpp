#include <celkit/core/nearest_points.h>

#include <cmath>

#include <opencv2/core/mat.hpp>
#include <opencv2/flann.hpp>

#include <celkit/core/error.h>

namespace celkit {
namespace {

cv::Mat as_features(const std::vector<cv::Point2d>& points) {
  cv::Mat m(static_cast<int>(points.size()), 2, CV_32F);
  for (std::size_t i = 0; i < points.size(); ++i) {
    m.at<float>(static_cast<int>(i), 0) = static_cast<float>(points[i].x);
    m.at<float>(static_cast<int>(i), 1) = static_cast<float>(points[i].y);
  }
  return m;
}

}  // namespace

struct NearestPoints::Impl {
  cv::Mat features;  // the index keeps a reference to it
  cv::flann::Index tree;
};

NearestPoints::NearestPoints(const std::vector<cv::Point2d>& points) : impl_(std::make_unique<Impl>()) {
  if (points.empty()) throw InputError("nearest points: no points to search");
  impl_->features = as_features(points);
  impl_->tree.build(impl_->features, cv::flann::KDTreeIndexParams(1));
}

NearestPoints::~NearestPoints() = default;

std::vector<NearestPoints::Hit> NearestPoints::nearest(const std::vector<cv::Point2d>& queries) const {
  if (queries.empty()) return {};
  cv::Mat index, dist2;
  impl_->tree.knnSearch(as_features(queries), index, dist2, 1, cv::flann::SearchParams(-1));  // -1: exact
  std::vector<Hit> hits(queries.size());
  for (std::size_t i = 0; i < hits.size(); ++i) {
    hits[i] = {static_cast<std::size_t>(index.at<int>(static_cast<int>(i))),
               std::sqrt(static_cast<double>(dist2.at<float>(static_cast<int>(i))))};
  }
  return hits;
}

}  // namespace celkit
