#include <celkit/resequence/gate_weave.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <set>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>

namespace celkit::resequence {
namespace {

// Room around both silhouettes, so that the correlation's wrap-around meets only empty pixels.
constexpr int kMarginPx = 16;

// A side the DFT handles fast, and even: on an odd side cv::phaseCorrelate reads a move half a
// pixel off (measured: a disc moved by (3, -2) read as (3.5, -1.5)).
int even_dft_side(int side) {
  int s = cv::getOptimalDFTSize(side);
  while (s % 2) s = cv::getOptimalDFTSize(s + 1);
  return s;
}

cv::Mat padded(const cv::Mat& mask, cv::Rect region, cv::Size size) {
  cv::Mat out;
  mask(region).convertTo(out, CV_32F, 1.0 / 255);
  cv::copyMakeBorder(out, out, 0, size.height - region.height, 0, size.width - region.width, cv::BORDER_CONSTANT, 0);
  return out;
}

// Least squares of one axis against powers of the frame place (centred and scaled for
// conditioning): the fitted value at k, and the residual sum of squares.
std::pair<double, double> polynomial_fit(const std::vector<FramePosition>& around, bool along_x, int degree, double k,
                                         double scale) {
  const int n = static_cast<int>(around.size());
  cv::Mat design(n, degree + 1, CV_64F), value(n, 1, CV_64F), coefficients;
  for (int i = 0; i < n; ++i) {
    const double s = (around[i].frame - k) / scale;
    for (int d = 0; d <= degree; ++d) design.at<double>(i, d) = std::pow(s, d);
    value.at<double>(i) = along_x ? around[i].position.x : around[i].position.y;
  }
  cv::solve(design, value, coefficients, cv::DECOMP_SVD);
  const cv::Mat residual = design * coefficients - value;
  return {coefficients.at<double>(0), residual.dot(residual)};
}

}  // namespace

cv::Point2d silhouette_offset(const cv::Mat& reference, const cv::Mat& mask) {
  CV_Assert(reference.type() == CV_8UC1 && mask.type() == CV_8UC1 && reference.size() == mask.size());
  const cv::Mat a = reference != 0, b = mask != 0;
  if (cv::countNonZero(a) == 0 || cv::countNonZero(b) == 0) return {0, 0};
  const cv::Rect box = cv::boundingRect(a | b);
  const cv::Rect region = cv::Rect(box.x - kMarginPx, box.y - kMarginPx, box.width + 2 * kMarginPx,
                                   box.height + 2 * kMarginPx) &
                          cv::Rect(0, 0, mask.cols, mask.rows);
  const cv::Size size(even_dft_side(region.width + kMarginPx), even_dft_side(region.height + kMarginPx));
  return cv::phaseCorrelate(padded(a, region, size), padded(b, region, size));
}

WeaveEstimate weave_correction(const std::vector<FramePosition>& around, int a, int b, double k) {
  std::set<int> seen;
  const FramePosition* pa = nullptr;
  const FramePosition* pb = nullptr;
  double span = 1;
  for (const FramePosition& f : around) {
    if (!seen.insert(f.frame).second)
      throw InputError("gate weave: frame " + std::to_string(f.frame) + " is given twice");
    if (f.frame == a) pa = &f;
    if (f.frame == b) pb = &f;
    span = std::max(span, std::abs(f.frame - k));
  }
  WeaveEstimate e;
  const int n = static_cast<int>(around.size());
  if (n < 4 || !pa || !pb || a == b) return e;
  const auto [qx, sx] = polynomial_fit(around, true, 2, k, span);
  const auto [qy, sy] = polynomial_fit(around, false, 2, k, span);
  e.weave_px = std::sqrt((sx + sy) / (n - 3));
  if (e.weave_px < kMinWeavePx) return e;
  const double t = (k - a) / (b - a);
  const cv::Point2d blend = (1 - t) * pa->position + t * pb->position;
  e.shift = cv::Point2d(polynomial_fit(around, true, 1, k, span).first, polynomial_fit(around, false, 1, k, span).first) - blend;
  return e;
}

}  // namespace celkit::resequence
