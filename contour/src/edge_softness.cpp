#include <celkit/contour/edge_softness.h>

#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace celkit::contour {
namespace {

constexpr double kMaxSigmaPx = 2.0;
constexpr int kBisections = 10;  // sigma to 2 px / 2^10

cv::Mat blurred(const cv::Mat& coverage, double sigma) {
  const int half = static_cast<int>(std::ceil(3 * sigma));
  cv::Mat out;
  cv::GaussianBlur(coverage, out, cv::Size(2 * half + 1, 2 * half + 1), sigma, sigma, cv::BORDER_REPLICATE);
  return out;
}

}  // namespace

double edge_softness(const cv::Mat& alpha) {
  CV_Assert(alpha.type() == CV_32FC1);
  cv::Mat gx, gy, magnitude;
  cv::Sobel(alpha, gx, CV_32F, 1, 0, 1, 0.5);  // central differences
  cv::Sobel(alpha, gy, CV_32F, 0, 1, 1, 0.5);
  cv::magnitude(gx, gy, magnitude);
  const double length = cv::sum(magnitude)[0];
  if (length <= 0) return 0;
  cv::Mat ramp;
  cv::multiply(alpha, 1 - alpha, ramp);
  return cv::sum(ramp)[0] / length;
}

cv::Mat soften_edge(const cv::Mat& coverage, double target) {
  CV_Assert(coverage.type() == CV_32FC1);
  // Only the part that holds the silhouette and the blur's reach.
  const int reach = static_cast<int>(std::ceil(3 * kMaxSigmaPx)) + 1;
  cv::Rect box = cv::boundingRect(coverage > 0);
  if (box.empty()) return coverage;
  box = cv::Rect(box.x - reach, box.y - reach, box.width + 2 * reach, box.height + 2 * reach) &
        cv::Rect(0, 0, coverage.cols, coverage.rows);
  const cv::Mat part = coverage(box);
  if (edge_softness(part) >= target) return coverage;
  double lo = 0, hi = kMaxSigmaPx;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (edge_softness(blurred(part, mid)) < target ? lo : hi) = mid;
  }
  cv::Mat out = coverage.clone();
  blurred(part, 0.5 * (lo + hi)).copyTo(out(box));
  return out;
}

}  // namespace celkit::contour
