#include <celkit/segment/lucas_kanade.h>

#include <vector>

#include <opencv2/imgproc.hpp>

namespace celkit::segment {
namespace {

// One pyramid level: refine `flow` in place by `iterations` Lucas-Kanade steps.
void refine_level(const cv::Mat& from, const cv::Mat& to, cv::Mat& flow, const LucasKanadeOptions& options) {
  cv::Mat ix, iy;
  cv::Sobel(from, ix, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(from, iy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  const cv::Size window(0, 0);
  const double sigma = options.window_sigma;
  cv::Mat a, b, c;  // structure tensor [a b; b c], fixed over the iterations
  cv::GaussianBlur(ix.mul(ix), a, window, sigma);
  cv::GaussianBlur(ix.mul(iy), b, window, sigma);
  cv::GaussianBlur(iy.mul(iy), c, window, sigma);
  a += options.regularization;
  c += options.regularization;
  const cv::Mat det = a.mul(c) - b.mul(b);

  cv::Mat map(from.size(), CV_32FC2);
  for (int it = 0; it < options.iterations; ++it) {
    for (int y = 0; y < from.rows; ++y) {
      const auto* f = flow.ptr<cv::Vec2f>(y);
      auto* m = map.ptr<cv::Vec2f>(y);
      for (int x = 0; x < from.cols; ++x) m[x] = cv::Vec2f(x + f[x][0], y + f[x][1]);
    }
    cv::Mat warped;
    cv::remap(to, warped, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    const cv::Mat it_diff = warped - from;
    cv::Mat bx, by;
    cv::GaussianBlur(ix.mul(it_diff), bx, window, sigma);
    cv::GaussianBlur(iy.mul(it_diff), by, window, sigma);
    // Solve [a b; b c] d = -[bx; by] per pixel (Cramer's rule).
    for (int y = 0; y < from.rows; ++y) {
      auto* f = flow.ptr<cv::Vec2f>(y);
      const float *pa = a.ptr<float>(y), *pb = b.ptr<float>(y), *pc = c.ptr<float>(y);
      const float *pd = det.ptr<float>(y), *px = bx.ptr<float>(y), *py = by.ptr<float>(y);
      for (int x = 0; x < from.cols; ++x) {
        f[x][0] += (-pc[x] * px[x] + pb[x] * py[x]) / pd[x];
        f[x][1] += (pb[x] * px[x] - pa[x] * py[x]) / pd[x];
      }
    }
  }
}

}  // namespace

cv::Mat lucas_kanade_flow(const cv::Mat& from, const cv::Mat& to, const LucasKanadeOptions& options) {
  CV_Assert(from.type() == CV_32FC1 && to.type() == CV_32FC1 && from.size() == to.size());
  std::vector<cv::Mat> from_pyramid{from}, to_pyramid{to};
  for (int level = 1; level < options.levels && from_pyramid.back().cols >= 32 && from_pyramid.back().rows >= 32;
       ++level) {
    cv::Mat f, t;
    cv::pyrDown(from_pyramid.back(), f);
    cv::pyrDown(to_pyramid.back(), t);
    from_pyramid.push_back(f);
    to_pyramid.push_back(t);
  }
  cv::Mat flow = cv::Mat::zeros(from_pyramid.back().size(), CV_32FC2);
  for (int level = static_cast<int>(from_pyramid.size()) - 1; level >= 0; --level) {
    if (flow.size() != from_pyramid[level].size()) {
      cv::resize(flow, flow, from_pyramid[level].size(), 0, 0, cv::INTER_LINEAR);
      flow *= 2.0;
    }
    refine_level(from_pyramid[level], to_pyramid[level], flow, options);
  }
  return flow;
}

}  // namespace celkit::segment
