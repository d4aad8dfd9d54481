#include <celkit/vectorize/ink_mask.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>

namespace celkit::vectorize {
namespace {

constexpr double kDarkPaper = 0.25;

// Lightness in [0, 1]: the smallest colour channel, alpha composited over white.
cv::Mat lightness(const cv::Mat& image) {
  cv::Mat f;
  image.convertTo(f, CV_32F, 1.0 / full_scale(image.depth()));
  std::vector<cv::Mat> ch;
  cv::split(f, ch);
  const bool alpha = ch.size() == 2 || ch.size() == 4;
  const std::size_t colours = alpha ? ch.size() - 1 : ch.size();
  cv::Mat l = ch[0].clone();
  for (std::size_t k = 1; k < colours; ++k) l = cv::min(l, ch[k]);
  if (alpha) l = l.mul(ch.back()) + (1.0 - ch.back());
  return l;
}

}  // namespace

cv::Mat ink_contrast(const cv::Mat& image) {
  const cv::Mat l = lightness(image);
  // The paper: closing removes dark lines thinner than the window; the blur smooths its seams.
  const int window = std::max(15, static_cast<int>(std::lround(0.02 * std::hypot(l.cols, l.rows))) | 1);
  cv::Mat paper;
  cv::morphologyEx(l, paper, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {window, window}));
  cv::GaussianBlur(paper, paper, {0, 0}, window / 3.0);
  if (cv::countNonZero(paper < kDarkPaper) > static_cast<int>(paper.total() / 2)) {
    throw InputError("the image is dark almost everywhere (no light paper to find ink on): not line art");
  }
  return 1.0 - l / cv::max(paper, kDarkPaper);  // 0 on paper, towards 1 for black ink
}

cv::Mat threshold_ink(const cv::Mat& contrast) {
  cv::Mat contrast8;
  contrast.convertTo(contrast8, CV_8U, 255.0);
  cv::Mat unused;
  const double otsu = cv::threshold(contrast8, unused, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  const double level = std::max(otsu, 255.0 * kMinInkContrast);
  cv::Mat ink;
  cv::threshold(contrast8, ink, level, 255, cv::THRESH_BINARY);
  return ink;
}

cv::Mat ink_mask(const cv::Mat& image) { return threshold_ink(ink_contrast(image)); }

}  // namespace celkit::vectorize
