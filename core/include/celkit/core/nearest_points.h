#pragma once
// Exact nearest-neighbour queries among 2-D points (a k-d tree from OpenCV's FLANN), the same
// answer for the same points in every run.
#include <memory>
#include <vector>

#include <opencv2/core/types.hpp>

namespace celkit {

class NearestPoints {
 public:
  // Throws InputError if `points` is empty.
  explicit NearestPoints(const std::vector<cv::Point2d>& points);
  ~NearestPoints();

  struct Hit {
    std::size_t index = 0;  // into the points given to the constructor
    double distance = 0;
  };
  // The nearest of the points to each query point.
  std::vector<Hit> nearest(const std::vector<cv::Point2d>& queries) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace celkit
