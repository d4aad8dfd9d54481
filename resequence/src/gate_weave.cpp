#include <celkit/resequence/gate_weave.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/median.h>

namespace celkit::resequence {
namespace {

// Room around both silhouettes, so that the correlation's wrap-around meets only empty pixels.
constexpr int kMarginPx = 16;
// A frame off the robust line by more than 3 robust deviations (1.4826 median residuals) and 1 px
// is an outlier. The kid's scans weave by up to 2 px a frame: 8 frames' residuals stay within 3 px.
constexpr double kOutlierSpread = 3.0;
constexpr double kOutlierFloorPx = 1.0;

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
// conditioning): the fitted value at k, and each frame's residual.
struct AxisFit {
  double at_k = 0;
  std::vector<double> residual;
  double squares() const {
    double sum = 0;
    for (double r : residual) sum += r * r;
    return sum;
  }
};

AxisFit polynomial_fit(const std::vector<FramePosition>& around, bool along_x, int degree, double k, double scale) {
  const int n = static_cast<int>(around.size());
  cv::Mat design(n, degree + 1, CV_64F), value(n, 1, CV_64F), coefficients;
  for (int i = 0; i < n; ++i) {
    const double s = (around[i].frame - k) / scale;
    for (int d = 0; d <= degree; ++d) design.at<double>(i, d) = std::pow(s, d);
    value.at<double>(i) = along_x ? around[i].position.x : around[i].position.y;
  }
  cv::solve(design, value, coefficients, cv::DECOMP_SVD);
  const cv::Mat residual = design * coefficients - value;
  return {coefficients.at<double>(0), std::vector<double>(residual.begin<double>(), residual.end<double>())};
}

// Each frame's residual from the Theil-Sen line of one axis (the median of the pairwise slopes,
// then the median intercept), which a few frames far off do not tilt.
std::vector<double> robust_residuals(const std::vector<FramePosition>& around, bool along_x) {
  const auto value = [&](const FramePosition& f) { return along_x ? f.position.x : f.position.y; };
  std::vector<double> slopes, intercepts, out;
  for (std::size_t i = 0; i < around.size(); ++i)
    for (std::size_t j = i + 1; j < around.size(); ++j)
      slopes.push_back((value(around[j]) - value(around[i])) / (around[j].frame - around[i].frame));
  const double slope = upper_median(std::move(slopes));
  for (const FramePosition& f : around) intercepts.push_back(value(f) - slope * f.frame);
  const double intercept = upper_median(std::move(intercepts));
  for (const FramePosition& f : around) out.push_back(value(f) - intercept - slope * f.frame);
  return out;
}

// The frames but those far off the line through them (a frame segmented in part, say): more
// than kOutlierSpread robust deviations and kOutlierFloorPx from it. The keys a and b stay.
std::vector<FramePosition> without_outliers(const std::vector<FramePosition>& around, int a, int b) {
  const std::vector<double> x = robust_residuals(around, true), y = robust_residuals(around, false);
  std::vector<double> off(around.size());
  for (std::size_t i = 0; i < around.size(); ++i) off[i] = std::hypot(x[i], y[i]);
  const double limit = std::max(kOutlierFloorPx, kOutlierSpread * 1.4826 * upper_median(off));
  std::vector<FramePosition> kept;
  for (std::size_t i = 0; i < around.size(); ++i)
    if (off[i] <= limit || around[i].frame == a || around[i].frame == b) kept.push_back(around[i]);
  return kept;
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
  if (around.size() < 4 || !pa || !pb || a == b) return e;
  const std::vector<FramePosition> kept = without_outliers(around, a, b);
  const int n = static_cast<int>(kept.size());
  if (n < 4) return e;
  e.weave_px = std::sqrt((polynomial_fit(kept, true, 2, k, span).squares() +
                          polynomial_fit(kept, false, 2, k, span).squares()) / (n - 3));
  if (e.weave_px < kMinWeavePx) return e;
  const double t = (k - a) / (b - a);
  const cv::Point2d blend = (1 - t) * pa->position + t * pb->position;
  const cv::Point2d on_line(polynomial_fit(kept, true, 1, k, span).at_k, polynomial_fit(kept, false, 1, k, span).at_k);
  e.shift = on_line - blend;
  return e;
}

}  // namespace celkit::resequence
