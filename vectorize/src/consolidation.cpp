#include <celkit/vectorize/consolidation.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <celkit/vectorize/thinning.h>

namespace celkit::vectorize {

double typical_line_width(const cv::Mat& ink) {
  return typical_line_width(ink, thin_ink(ink));
}

double typical_line_width(const cv::Mat& ink, const cv::Mat& skeleton) {
  // The ink's area over its skeleton's length: the mean width of its lines, without the
  // half-pixel steps of the distance to the paper.
  double length = 0;
  for (int y = 0; y < skeleton.rows; ++y) {
    const uchar* row = skeleton.ptr<uchar>(y);
    const uchar* below = y + 1 < skeleton.rows ? skeleton.ptr<uchar>(y + 1) : nullptr;
    for (int x = 0; x < skeleton.cols; ++x) {
      if (!row[x]) continue;
      if (x + 1 < skeleton.cols && row[x + 1]) length += 1;  // steps right and down, then the
      if (below && below[x]) length += 1;                      // diagonals where no such step
      if (below && x + 1 < skeleton.cols && below[x + 1] && !row[x + 1] && !below[x]) length += std::sqrt(2.0);
      if (below && x > 0 && below[x - 1] && !row[x - 1] && !below[x]) length += std::sqrt(2.0);
    }
  }
  if (length == 0) return 1;
  return std::max(1.0, cv::countNonZero(ink) / length);
}

cv::Mat close_bundles(const cv::Mat& ink, double gap_px) {
  cv::Mat out = ink != 0;
  // Dilating by r from both sides bridges every gap of 2r px or less; eroding by r restores the
  // bands' outer edges.
  const int r = static_cast<int>(std::lround(0.5 * gap_px));
  if (r < 1) return out;
  cv::morphologyEx(out, out, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1}));
  return out;
}

}  // namespace celkit::vectorize
