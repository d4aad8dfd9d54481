#pragma once
// The width of drawn lines, measured on the ink: along a chain of skeleton pixels, the ink in a
// square around each pixel divided by the length of the chain inside it. The square is twice the
// line's half-width across (at least 7 px), so it holds the whole width; unlike twice the
// distance to the paper, the measure has no bias on diagonal lines. Where two lines overlap (a
// crossing) it reads their combined width.
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace celkit::vectorize {

class LineWidth {
 public:
  explicit LineWidth(const cv::Mat& ink);  // CV_8U, nonzero = ink

  // The width at every pixel of the chain (pixels, end to end).
  std::vector<double> along(const std::vector<cv::Point>& chain) const;
  // Twice the distance from p to the paper: the widest line that could pass there.
  double at(cv::Point2d p) const;

 private:
  cv::Mat radius_;    // distance transform of the ink
  cv::Mat ink_area_;  // integral image of the ink
};

}  // namespace celkit::vectorize
