#include <celkit/vectorize/line_width.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace celkit::vectorize {

LineWidth::LineWidth(const cv::Mat& ink) {
  const cv::Mat binary = ink != 0;
  cv::distanceTransform(binary, radius_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::integral(binary / 255, ink_area_, CV_32S);
}

double LineWidth::at(cv::Point2d p) const {
  const int x = std::clamp(static_cast<int>(std::lround(p.x)), 0, radius_.cols - 1);
  const int y = std::clamp(static_cast<int>(std::lround(p.y)), 0, radius_.rows - 1);
  return std::max(1.0, 2.0 * radius_.at<float>(y, x) - 1.0);
}

std::vector<double> LineWidth::along(const std::vector<cv::Point>& chain) const {
  std::vector<double> w(chain.size());
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const cv::Point p = chain[i];
    const int reach = std::max(3, static_cast<int>(std::ceil(2.0 * radius_.at<float>(p))));
    const cv::Rect box = cv::Rect(p.x - reach, p.y - reach, 2 * reach + 1, 2 * reach + 1) & cv::Rect(0, 0, radius_.cols, radius_.rows);
    double length = 0;
    for (std::size_t k = i; k > 0 && box.contains(chain[k - 1]); --k) length += cv::norm(chain[k] - chain[k - 1]);
    for (std::size_t k = i; k + 1 < chain.size() && box.contains(chain[k + 1]); ++k) length += cv::norm(chain[k + 1] - chain[k]);
    const int area = ink_area_.at<int>(box.br()) - ink_area_.at<int>(box.y, box.br().x) -
                     ink_area_.at<int>(box.br().y, box.x) + ink_area_.at<int>(box.tl());
    // Where the chain is too short to measure (a dot), fall back to the distance to the paper.
    w[i] = length >= reach ? area / length : at(cv::Point2d(p));
  }
  return w;
}

}  // namespace celkit::vectorize
