#include <celkit/vectorize/cross_section.h>

#include <algorithm>
#include <cmath>

namespace celkit::vectorize {
namespace {

bool is_ink(const cv::Mat& ink, cv::Point2d p) {
  const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
  return x >= 0 && y >= 0 && x < ink.cols && y < ink.rows && ink.at<std::uint8_t>(y, x) != 0;
}

// The last sample from `p` along `direction`, in steps, that is still ink, up to `reach`;
// negative if the ink goes on past `reach`.
double ink_extent(const cv::Mat& ink, cv::Point2d p, cv::Point2d direction, double step, double reach) {
  double s = 0;
  while (is_ink(ink, p + (s + step) * direction)) {
    s += step;
    if (s > reach) return -1;
  }
  return s;
}

// Widths where no cross-section could be measured, from the measured ones beside them: linear
// between two, the nearest one past the last.
void interpolate_widths(std::vector<StrokeVertex>& v, const std::vector<bool>& measured) {
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (measured[i]) at.push_back(i);
  if (at.empty()) return;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (measured[i]) continue;
    const auto next = std::lower_bound(at.begin(), at.end(), i);
    if (next == at.begin()) {
      v[i].thickness = v[*next].thickness;
    } else if (next == at.end()) {
      v[i].thickness = v[at.back()].thickness;
    } else {
      const std::size_t a = *(next - 1), b = *next;
      const double s = static_cast<double>(i - a) / static_cast<double>(b - a);
      v[i].thickness = (1 - s) * v[a].thickness + s * v[b].thickness;
    }
  }
}

}  // namespace

void centre_on_ink(std::vector<StrokeVertex>& v, const cv::Mat& ink, const CrossSectionOptions& o) {
  if (v.size() < 3) return;
  std::vector<StrokeVertex> out = v;
  std::vector<bool> measured(v.size(), false);
  const std::size_t n = v.size();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const cv::Point2d p = v[i].position;
    if (!is_ink(ink, p)) continue;
    cv::Point2d t = v[std::min(i + 2, n - 1)].position - v[i >= 2 ? i - 2 : 0].position;
    const double length = cv::norm(t);
    if (length <= 0) continue;
    t *= 1.0 / length;
    const cv::Point2d normal(-t.y, t.x);
    const double longest = o.longest_over_width * std::max(1.0, v[i].thickness);
    const double plus = ink_extent(ink, p, normal, o.step_px, longest), minus = ink_extent(ink, p, -normal, o.step_px, longest);
    if (plus < 0 || minus < 0) continue;
    const double across = plus + minus + o.step_px;
    if (across > longest) continue;
    out[i].position = p + 0.5 * (plus - minus) * normal;
    out[i].thickness = across;
    measured[i] = true;
  }
  interpolate_widths(out, measured);
  v = std::move(out);
}

}  // namespace celkit::vectorize
