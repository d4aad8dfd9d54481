#include <celkit/vectorize/potrace_outlines.h>

#include <cmath>
#include <memory>

#include <potracelib.h>

#include <celkit/core/error.h>

namespace celkit::vectorize {
namespace {

constexpr int kWordBits = 8 * sizeof(potrace_word);
constexpr double kStep = 0.25;

// potrace puts pixel (x, y) on the square [x, x+1] x [y, y+1]; celkit puts its centre at (x, y).
cv::Point2d to_celkit(const potrace_dpoint_t& p) { return {p.x - 0.5, p.y - 0.5}; }

}  // namespace

std::vector<std::vector<cv::Point2d>> potrace_outlines(const cv::Mat& ink) {
  const int words = (ink.cols + kWordBits - 1) / kWordBits;
  std::vector<potrace_word> map(static_cast<std::size_t>(words) * ink.rows, 0);
  for (int y = 0; y < ink.rows; ++y)
    for (int x = 0; x < ink.cols; ++x)
      if (ink.at<uchar>(y, x)) {
        map[static_cast<std::size_t>(y) * words + x / kWordBits] |= potrace_word{1} << (kWordBits - 1 - x % kWordBits);
      }
  potrace_bitmap_t bitmap{ink.cols, ink.rows, words, map.data()};
  const std::unique_ptr<potrace_param_t, void (*)(potrace_param_t*)> param(potrace_param_default(), potrace_param_free);
  if (!param) throw NumericError("potrace: out of memory");
  const std::unique_ptr<potrace_state_t, void (*)(potrace_state_t*)> state(potrace_trace(param.get(), &bitmap),
                                                                           potrace_state_free);
  if (!state || state->status != POTRACE_STATUS_OK) throw NumericError("potrace: tracing failed");

  std::vector<std::vector<cv::Point2d>> outlines;
  for (const potrace_path_t* path = state->plist; path; path = path->next) {
    const potrace_curve_t& c = path->curve;
    std::vector<cv::Point2d> line;
    cv::Point2d pen = to_celkit(c.c[c.n - 1][2]);
    for (int i = 0; i < c.n; ++i) {
      const cv::Point2d end = to_celkit(c.c[i][2]);
      if (c.tag[i] == POTRACE_CORNER) {
        line.push_back(to_celkit(c.c[i][1]));
        line.push_back(end);
      } else {
        const cv::Point2d a = to_celkit(c.c[i][0]), b = to_celkit(c.c[i][1]);
        const int n = std::max(1, static_cast<int>(std::ceil((cv::norm(a - pen) + cv::norm(b - a) + cv::norm(end - b)) / kStep)));
        for (int k = 1; k <= n; ++k) {
          const double t = static_cast<double>(k) / n, u = 1 - t;
          line.push_back(u * u * u * pen + 3 * u * u * t * a + 3 * u * t * t * b + t * t * t * end);
        }
      }
      pen = end;
    }
    outlines.push_back(std::move(line));
  }
  return outlines;
}

}  // namespace celkit::vectorize
