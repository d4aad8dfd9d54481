#include <celkit/calm/boil_centring.h>

#include <algorithm>
#include <set>

#include <opencv2/core.hpp>

#include <celkit/core/error.h>

namespace celkit::calm {

std::vector<double> centring_weights(const std::vector<double>& taus) {
  if (std::set<double>(taus.begin(), taus.end()).size() < 2) throw InputError("boil centring: fewer than two frames");
  cv::Mat basis(static_cast<int>(taus.size()), 2, CV_64F);
  for (int j = 0; j < basis.rows; ++j) basis.at<double>(j, 0) = 1, basis.at<double>(j, 1) = taus[j];
  const cv::Mat solution = (basis.t() * basis).inv(cv::DECOMP_LU) * basis.t();
  return solution.row(0);
}

StrokeGraph centre_on_boil(const std::vector<StrokeGraph>& frames, int k, int radius, const MotionOptions& motion) {
  const int first = std::max(0, k - radius), last = std::min(static_cast<int>(frames.size()) - 1, k + radius);
  if (last - first < 2) return frames[k];
  std::vector<double> taus;
  for (int j = first; j <= last; ++j) taus.push_back(j - k);
  const std::vector<double> weights = centring_weights(taus);
  const cv::Size size(frames[k].width, frames[k].height);
  cv::Mat identity(size, CV_32FC2);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) identity.at<cv::Point2f>(y, x) = cv::Point2f(static_cast<float>(x), static_cast<float>(y));
  cv::Mat positions = identity.clone();
  for (int j = first; j <= last; ++j)
    if (j != k) positions += (extract_motion(frames[k], frames[j], motion).positions() - identity) * weights[j - first];
  return MotionField(std::move(positions)).deform(frames[k]);
}

}  // namespace celkit::calm
