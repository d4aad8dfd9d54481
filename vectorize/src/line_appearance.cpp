#include <celkit/vectorize/line_appearance.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <celkit/core/stroke_raster.h>

namespace celkit::vectorize {
namespace {

constexpr double kNearLinesPx = 6;     // the fit looks this far around the drawn lines (3 widest blurs)
constexpr double kBlurStepPx = 0.25;
constexpr double kMaxBlurPx = 2.0;
constexpr double kLightestInk = 0.05;  // the darkness is at least this
// A wider blur is taken only if it fits by this share better: on a tie (sigma 0.25 px is nearly no
// blur on the pixel grid) the sharper look wins, not the 8-bit rounding.
constexpr double kBlurGain = 0.005;

}  // namespace

LineAppearance fit_line_appearance(const StrokeGraph& graph, const cv::Mat& image) {
  if (graph.strokes.empty() || image.cols != graph.width || image.rows != graph.height) return {};
  cv::Mat coverage;
  render_strokes_antialiased(graph, image.size()).convertTo(coverage, CV_32F, 1.0 / 255);
  cv::Mat near;
  const int reach = static_cast<int>(kNearLinesPx);
  cv::dilate(coverage > 0, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * reach + 1, 2 * reach + 1}));
  // Only the drawing's bounding box, with room for the widest blur.
  const int margin = static_cast<int>(std::ceil(3 * kMaxBlurPx));
  const cv::Rect box = (cv::boundingRect(near) + cv::Size(2 * margin, 2 * margin) - cv::Point(margin, margin)) &
                       cv::Rect(0, 0, image.cols, image.rows);
  const cv::Mat dark = 1.0 - line_art_grey(image(box)), inside = near(box), drawn = coverage(box);
  LineAppearance best;
  double best_error = -1;
  for (double sigma = 0; sigma <= kMaxBlurPx + 1e-9; sigma += kBlurStepPx) {
    cv::Mat b;  // a new buffer: `drawn` is a view of the coverage, which must stay unblurred
    if (sigma > 0) cv::GaussianBlur(drawn, b, {0, 0}, sigma);
    else b = drawn;
    // dark = k b + c by least squares over the pixels near the lines.
    double n = 0, sb = 0, sd = 0, sbb = 0, sbd = 0, sdd = 0;
    for (int y = 0; y < b.rows; ++y) {
      const float* pb = b.ptr<float>(y);
      const float* pd = dark.ptr<float>(y);
      const uchar* in = inside.ptr<uchar>(y);
      for (int x = 0; x < b.cols; ++x) {
        if (!in[x]) continue;
        n += 1, sb += pb[x], sd += pd[x], sbb += pb[x] * pb[x], sbd += pb[x] * pd[x], sdd += pd[x] * pd[x];
      }
    }
    const double var_b = sbb - sb * sb / n, cov = sbd - sb * sd / n, var_d = sdd - sd * sd / n;
    if (n < 2 || var_b <= 0) continue;
    const double k = std::clamp(cov / var_b, kLightestInk, 1.0);
    const double error = std::max(0.0, var_d - 2 * k * cov + k * k * var_b);  // the residual with the best offset
    if (best_error < 0 || error < (1 - kBlurGain) * best_error) best_error = error, best = {k, sigma};
  }
  return best;
}

}  // namespace celkit::vectorize
