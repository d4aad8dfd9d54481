#pragma once
// Dense Lucas-Kanade optical flow [LK81], coarse to fine: at every pixel the 2x2 normal
// equations of brightness constancy over a Gaussian window, solved with a small Tikhonov term
// so that flat regions get zero flow instead of noise.
#include <opencv2/core/mat.hpp>

namespace celkit::segment {

struct LucasKanadeOptions {
  int levels = 4;                // pyramid levels (each halves the size); motions up to ~2^levels px
  int iterations = 3;            // warp-and-solve rounds per level
  double window_sigma = 2.0;     // Gaussian integration window, pixels
  double regularization = 1e-4;  // added to the structure tensor's diagonal (intensity^2 units)
};

// Flow from `from` to `to` (both CV_32F, one channel, same size): returns CV_32FC2 (dx, dy) in
// pixels such that from(x, y) ~ to(x + dx, y + dy).
cv::Mat lucas_kanade_flow(const cv::Mat& from, const cv::Mat& to, const LucasKanadeOptions& options = {});

}  // namespace celkit::segment
