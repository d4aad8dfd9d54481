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
constexpr double kWeaveAgreement = 2.0;  // standard deviations a wider window's line may move by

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
// conditioning): the fitted value at k, each frame's residual, and the sum of the squared weights
// by which the frames' values make the value at k (its variance is that times the noise's).
struct AxisFit {
  double at_k = 0;
  std::vector<double> residual;
  double leverage = 0;
  double squares() const {
    double sum = 0;
    for (double r : residual) sum += r * r;
    return sum;
  }
};

AxisFit polynomial_fit(const std::vector<FramePosition>& around, bool along_x, int degree, double k, double scale) {
  const int n = static_cast<int>(around.size());
  cv::Mat design(n, degree + 1, CV_64F), value(n, 1, CV_64F), coefficients, at_k = cv::Mat::zeros(degree + 1, 1, CV_64F), z;
  for (int i = 0; i < n; ++i) {
    const double s = (around[i].frame - k) / scale;
    for (int d = 0; d <= degree; ++d) design.at<double>(i, d) = std::pow(s, d);
    value.at<double>(i) = along_x ? around[i].position.x : around[i].position.y;
  }
  cv::solve(design, value, coefficients, cv::DECOMP_SVD);
  const cv::Mat residual = design * coefficients - value;
  at_k.at<double>(0) = 1;
  cv::solve(design.t() * design, at_k, z, cv::DECOMP_SVD);
  const cv::Mat weights = design * z;
  return {coefficients.at<double>(0), std::vector<double>(residual.begin<double>(), residual.end<double>()),
          weights.dot(weights)};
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

// The `side` frames nearest k on each side (fewer where there are fewer).
std::vector<FramePosition> nearest_each_side(const std::vector<FramePosition>& frames, double k, int side) {
  std::vector<FramePosition> before, after;
  for (const FramePosition& f : frames) (f.frame < k ? before : after).push_back(f);
  const auto by_distance = [&](const FramePosition& p, const FramePosition& q) { return std::abs(p.frame - k) < std::abs(q.frame - k); };
  std::sort(before.begin(), before.end(), by_distance);
  std::sort(after.begin(), after.end(), by_distance);
  before.resize(std::min<std::size_t>(before.size(), side));
  after.resize(std::min<std::size_t>(after.size(), side));
  before.insert(before.end(), after.begin(), after.end());
  return before;
}

double span_about(const std::vector<FramePosition>& frames, double k) {
  double span = 1;
  for (const FramePosition& f : frames) span = std::max(span, std::abs(f.frame - k));
  return span;
}

// The line through `window` at k, and the standard deviation that the frames' jitter (of
// variance `noise` per axis) gives its value there.
struct LineAtK {
  cv::Point2d at_k;
  double sd = 0;
};

LineAtK line_at(const std::vector<FramePosition>& window, double k, double noise) {
  const double scale = span_about(window, k);
  const AxisFit x = polynomial_fit(window, true, 1, k, scale), y = polynomial_fit(window, false, 1, k, scale);
  return {{x.at_k, y.at_k}, std::sqrt(noise * x.leverage)};  // the leverage is the same on both axes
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
  bool has_a = false, has_b = false;
  for (const FramePosition& f : around) {
    if (!seen.insert(f.frame).second)
      throw InputError("gate weave: frame " + std::to_string(f.frame) + " is given twice");
    has_a = has_a || f.frame == a, has_b = has_b || f.frame == b;
  }
  WeaveEstimate e;
  if (around.size() < 4 || !has_a || !has_b || a == b) return e;
  // The frames nearest the hole, `side` a side, but those far off the line through them.
  const auto window = [&](int side) { return without_outliers(nearest_each_side(around, k, side), a, b); };
  const std::vector<FramePosition> local = window(kWeaveSide);
  const int n = static_cast<int>(local.size());
  if (n < 4) return e;
  const double scale = span_about(local, k);
  e.weave_px = std::sqrt((polynomial_fit(local, true, 2, k, scale).squares() +
                          polynomial_fit(local, false, 2, k, scale).squares()) / (n - 3));
  if (e.weave_px < kMinWeavePx) return e;
  // Lepski's rule: widen while the wider line stays, on each axis, within kWeaveAgreement
  // standard deviations of every narrower line's value; a bias the widening brings in shows as
  // a drift out of them.
  const double noise = 0.5 * e.weave_px * e.weave_px;  // per axis
  std::vector<LineAtK> accepted{line_at(local, k, noise)};
  e.frames = n;
  const auto before = std::count_if(around.begin(), around.end(), [&](const FramePosition& f) { return f.frame < k; });
  const int most = static_cast<int>(std::max<long>(before, static_cast<long>(around.size()) - before));
  for (int side = kWeaveSide + 1; side <= most; ++side) {
    const std::vector<FramePosition> wider = window(side);
    const LineAtK fit = line_at(wider, k, noise);
    const bool agrees = std::all_of(accepted.begin(), accepted.end(), [&](const LineAtK& l) {
      return std::abs(fit.at_k.x - l.at_k.x) <= kWeaveAgreement * l.sd && std::abs(fit.at_k.y - l.at_k.y) <= kWeaveAgreement * l.sd;
    });
    if (!agrees) break;
    accepted.push_back(fit), e.frames = static_cast<int>(wider.size());
  }
  const LineAtK& best = accepted.back();
  const auto place = [&](int frame) {
    return std::find_if(around.begin(), around.end(), [&](const FramePosition& f) { return f.frame == frame; })->position;
  };
  const double t = (k - a) / (b - a);
  e.shift = best.at_k - ((1 - t) * place(a) + t * place(b));
  return e;
}

}  // namespace celkit::resequence
