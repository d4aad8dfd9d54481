#include <celkit/vectorize/thinning.h>

#include <algorithm>
#include <array>
#include <vector>

#include <opencv2/core.hpp>

namespace celkit::vectorize {
namespace {

// A pixel's neighbourhood as 8 bits, in the paper's order from north, clockwise: bit 0 is p2
// (north), bit 1 p3 (north-east), ..., bit 7 p9 (north-west).
using Deletable = std::array<bool, 256>;

// Guo-Hall's deletion test for each neighbourhood, in sub-iteration 0 or 1.
Deletable deletion_table(int sub_iteration) {
  Deletable table{};
  for (int code = 0; code < 256; ++code) {
    const auto p = [code](int k) { return (code >> (k - 2)) & 1; };  // p(2) .. p(9)
    const auto no = [&p](int k) { return 1 - p(k); };
    // C(P): the 8-connected components of ink round the pixel.
    const int c = (no(2) & (p(3) | p(4))) + (no(4) & (p(5) | p(6))) + (no(6) & (p(7) | p(8))) + (no(8) & (p(9) | p(2)));
    const int n1 = (p(9) | p(2)) + (p(3) | p(4)) + (p(5) | p(6)) + (p(7) | p(8));
    const int n2 = (p(2) | p(3)) + (p(4) | p(5)) + (p(6) | p(7)) + (p(8) | p(9));
    const int n = std::min(n1, n2);
    const int m = sub_iteration == 0 ? ((p(6) | p(7) | no(9)) & p(8)) : ((p(2) | p(3) | no(5)) & p(4));
    table[code] = c == 1 && n >= 2 && n <= 3 && m == 0;
  }
  return table;
}

int neighbourhood(const cv::Mat& image, cv::Point q) {
  const uchar* above = image.ptr<uchar>(q.y - 1) + q.x;
  const uchar* row = image.ptr<uchar>(q.y) + q.x;
  const uchar* below = image.ptr<uchar>(q.y + 1) + q.x;
  return (above[0] != 0) | (above[1] != 0) << 1 | (row[1] != 0) << 2 | (below[1] != 0) << 3 | (below[0] != 0) << 4 |
         (below[-1] != 0) << 5 | (row[-1] != 0) << 6 | (above[-1] != 0) << 7;
}

}  // namespace

cv::Mat thin_ink(const cv::Mat& ink) {
  static const std::array<Deletable, 2> tables = {deletion_table(0), deletion_table(1)};
  cv::Mat image = (ink != 0) / 255;
  std::vector<cv::Point> live;  // the ink off the border: the pixels a sub-iteration may delete
  for (int y = 1; y + 1 < image.rows; ++y) {
    const uchar* row = image.ptr<uchar>(y);
    for (int x = 1; x + 1 < image.cols; ++x)
      if (row[x]) live.emplace_back(x, y);
  }
  std::vector<cv::Point> deleted;
  for (bool changed = true; changed;) {
    changed = false;
    for (const Deletable& deletable : tables) {
      // Every pixel decided on the image as it was before this sub-iteration, then deleted.
      deleted.clear();
      std::size_t kept = 0;
      for (const cv::Point q : live) {
        if (deletable[neighbourhood(image, q)]) deleted.push_back(q);
        else live[kept++] = q;
      }
      live.resize(kept);
      for (const cv::Point q : deleted) image.at<uchar>(q) = 0;
      changed = changed || !deleted.empty();
    }
  }
  return image * 255;
}

}  // namespace celkit::vectorize
