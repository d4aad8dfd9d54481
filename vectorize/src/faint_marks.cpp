#include <celkit/vectorize/faint_marks.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <celkit/core/chamfer.h>
#include <celkit/core/median.h>
#include <celkit/vectorize/ink_mask.h>
#include <celkit/vectorize/thinning.h>

namespace celkit::vectorize {
namespace {

constexpr double kPaperFromInkPx = 6;  // the paper's noise is measured this far from ink at least
constexpr double kMadToSigma = 1.4826;
constexpr int kNoiseStride = 3;  // a ninth of the paper is plenty for a median
constexpr double kAlongStepPx = 0.5;   // the cross-sections' spacing along a mark ...
constexpr double kAcrossPx = 1.5;      // ... their reach either side of it ...
constexpr double kAcrossStepPx = 0.25;  // ... and their step

// The robust spread of `values` at the pixels of `where`, every kNoiseStride-th in each direction:
// 1.4826 x their median absolute deviation.
double robust_spread(const cv::Mat& values, const cv::Mat& where) {
  std::vector<float> v;
  for (int y = 0; y < values.rows; y += kNoiseStride) {
    const float* p = values.ptr<float>(y);
    const uchar* w = where.ptr<uchar>(y);
    for (int x = 0; x < values.cols; x += kNoiseStride)
      if (w[x]) v.push_back(p[x]);
  }
  if (v.empty()) return 0;
  const float m = upper_median(v);
  for (float& x : v) x = std::abs(x - m);
  return kMadToSigma * upper_median(std::move(v));
}

// Drops the connected parts of `mask` whose skeleton is shorter than `min_length` pixels.
void drop_short_trails(cv::Mat& mask, double min_length) {
  cv::Mat labels;
  const int n = cv::connectedComponents(mask, labels, 8, CV_32S);
  const cv::Mat skeleton = thin_ink(mask);
  std::vector<int> length(static_cast<std::size_t>(n), 0);
  for (int y = 0; y < mask.rows; ++y) {
    const uchar* s = skeleton.ptr<uchar>(y);
    const int* l = labels.ptr<int>(y);
    for (int x = 0; x < mask.cols; ++x)
      if (s[x]) ++length[static_cast<std::size_t>(l[x])];
  }
  for (int y = 0; y < mask.rows; ++y) {
    uchar* m = mask.ptr<uchar>(y);
    const int* l = labels.ptr<int>(y);
    for (int x = 0; x < mask.cols; ++x)
      if (m[x] && length[static_cast<std::size_t>(l[x])] < min_length) m[x] = 0;
  }
}

}  // namespace

cv::Mat faint_mark_mask(const cv::Mat& contrast, const cv::Mat& ink, const FaintMarkOptions& options) {
  // A top-hat: the contrast smoothed across a mark, less its opening by a disc wider than a mark,
  // so that only thin lines stand out, not shading, shadows or uneven paper. The opening, unlike
  // a wide blur, does not rise beside a darker speck: a hatch stays whole up to where two cross.
  cv::Mat smoothed, around, from_ink;
  cv::GaussianBlur(contrast, smoothed, {0, 0}, options.smoothing_px);
  const int reach = static_cast<int>(std::lround(options.surround_px));
  cv::morphologyEx(smoothed, around, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * reach + 1, 2 * reach + 1}));
  smoothed -= around;
  cv::distanceTransform(ink == 0, from_ink, cv::DIST_L2, cv::DIST_MASK_5);  // within 3 % of exact; the levels are 1, 2 and 6 px
  const double noise = robust_spread(smoothed, from_ink > kPaperFromInkPx);
  const double level = std::max(options.min_contrast, options.noise_multiple * noise);
  const cv::Mat faint = smoothed > level;
  cv::Mat mask = faint & (from_ink > options.clearance_px);
  // A mark found clear of the ink is followed on towards it, as far as its own ridge goes: a
  // hatch that meets a line keeps its end.
  const cv::Mat reachable = faint & (from_ink > 1);
  for (int k = 0; k < static_cast<int>(std::ceil(options.clearance_px)); ++k) {
    cv::dilate(mask, mask, cv::Mat());
    mask &= reachable;
  }
  drop_short_trails(mask, options.min_length_px);
  return mask;
}

cv::Mat light_fragments(const cv::Mat& contrast, const cv::Mat& ink) {
  std::vector<float> dark;
  for (int y = 0; y < ink.rows; ++y) {
    const float* c = contrast.ptr<float>(y);
    const uchar* m = ink.ptr<uchar>(y);
    for (int x = 0; x < ink.cols; ++x)
      if (m[x]) dark.push_back(c[x]);
  }
  cv::Mat fragments = cv::Mat::zeros(ink.size(), CV_8U);
  if (dark.empty()) return fragments;
  const auto q95 = dark.begin() + static_cast<long>(0.95 * static_cast<double>(dark.size() - 1));
  std::nth_element(dark.begin(), q95, dark.end());
  const double level = kFragmentOfDarkness * *q95;
  cv::Mat labels;
  const int n = cv::connectedComponents(ink, labels, 8, CV_32S);
  std::vector<float> peak(static_cast<std::size_t>(n), 0.f);
  for (int y = 0; y < ink.rows; ++y) {
    const float* c = contrast.ptr<float>(y);
    const int* l = labels.ptr<int>(y);
    for (int x = 0; x < ink.cols; ++x) {
      float& p = peak[static_cast<std::size_t>(l[x])];
      p = std::max(p, c[x]);
    }
  }
  for (int y = 0; y < ink.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uchar* f = fragments.ptr<uchar>(y);
    for (int x = 0; x < ink.cols; ++x)
      if (l[x] > 0 && peak[static_cast<std::size_t>(l[x])] < level) f[x] = 255;
  }
  return fragments;
}

void measure_faint_widths(StrokeGraph& marks, const cv::Mat& contrast, double darkness) {
  const auto at = [&](cv::Point2d p) {  // bilinear, 0 off the image and where lighter than paper
    const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
    if (x < 0 || y < 0 || x + 1 >= contrast.cols || y + 1 >= contrast.rows) return 0.0;
    const double fx = p.x - x, fy = p.y - y;
    const double c = (1 - fy) * ((1 - fx) * contrast.at<float>(y, x) + fx * contrast.at<float>(y, x + 1)) +
                     fy * ((1 - fx) * contrast.at<float>(y + 1, x) + fx * contrast.at<float>(y + 1, x + 1));
    return std::max(0.0, c);
  };
  for (Stroke& s : marks.strokes) {
    const Polyline line = stroke_polyline(s);
    const std::vector<cv::Point2d> samples = sample_polyline(line, kAlongStepPx);
    std::vector<double> held;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const cv::Point2d d = samples[i] - samples[i - 1];
      const double length = cv::norm(d);
      if (length <= 0) continue;
      const cv::Point2d across(-d.y / length, d.x / length);
      double sum = 0;
      for (double u = -kAcrossPx; u <= kAcrossPx + 1e-9; u += kAcrossStepPx) sum += at(samples[i] + u * across) * kAcrossStepPx;
      held.push_back(sum);
    }
    if (held.empty()) held.push_back(at(line.front()));
    const double width = upper_median(std::move(held)) / darkness;
    for (StrokeVertex& v : s.points) v.thickness = width;
  }
}

void append_marks(StrokeGraph& lines, const StrokeGraph& marks) {
  int node_base = 0, stroke_base = 0, chain_base = 0;
  for (const auto& n : lines.nodes) node_base = std::max(node_base, n.id + 1);
  for (const auto& s : lines.strokes) stroke_base = std::max(stroke_base, s.id + 1);
  for (const auto& c : lines.chains) chain_base = std::max(chain_base, c.id + 1);
  for (StrokeNode n : marks.nodes) {
    n.id += node_base;
    for (int& s : n.strokes) s += stroke_base;
    lines.nodes.push_back(std::move(n));
  }
  for (Stroke s : marks.strokes) {
    s.id += stroke_base, s.from += node_base, s.to += node_base;
    lines.strokes.push_back(std::move(s));
  }
  for (StrokeChain c : marks.chains) {
    c.id += chain_base;
    for (int& s : c.strokes) s += stroke_base;
    lines.chains.push_back(std::move(c));
  }
}

cv::Mat marks_on_white(const cv::Mat& image) {
  const cv::Mat contrast = ink_contrast(image), ink = threshold_ink(contrast);
  cv::Mat reach;
  cv::distanceTransform((ink | faint_mark_mask(contrast, ink, {})) == 0, reach, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<float> blank;
  for (int y = 0; y < contrast.rows; ++y) {
    const float* c = contrast.ptr<float>(y);
    const float* r = reach.ptr<float>(y);
    for (int x = 0; x < contrast.cols; ++x)
      if (r[x] > kBlankPaperReach) blank.push_back(c[x]);
  }
  float noise = 0;  // blank paper's contrast is under the ink threshold, so the noise is under 1
  if (!blank.empty()) {
    const auto at = blank.begin() + static_cast<std::ptrdiff_t>(kPaperNoiseQuantile * static_cast<double>(blank.size() - 1));
    std::nth_element(blank.begin(), at, blank.end());
    noise = std::max(0.0f, *at);
  }
  const cv::Mat marks = cv::min(cv::max(contrast - noise, 0.0) / (1.0 - noise), 1.0);
  cv::Mat grey;
  marks.convertTo(grey, CV_8U, -255.0, 255.0);
  return grey;
}

}  // namespace celkit::vectorize
