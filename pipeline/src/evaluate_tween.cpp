#include "celkit/pipeline/evaluate_tween.h"

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "celkit/core/error.h"
#include "celkit/core/rgba.h"

namespace celkit::pipeline {
namespace {

constexpr float kInkBelow = 0.99f;

// The sum over `from` ink pixels of the distance to the nearest `to` ink pixel.
double summed_distance(const cv::Mat& from, const cv::Mat& to) {
  if (cv::countNonZero(to) == 0) return cv::countNonZero(from) * std::hypot(from.cols, from.rows);
  cv::Mat d;
  cv::distanceTransform(~to, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return cv::sum(d.setTo(0, ~from))[0];
}

}  // namespace

cv::Mat line_art_grey(const cv::Mat& image) {
  const cv::Mat rgba = straight_rgba(image);
  cv::Mat grey(rgba.size(), CV_32F);
  for (int y = 0; y < grey.rows; ++y) {
    const cv::Vec4f* p = rgba.ptr<cv::Vec4f>(y);
    float* g = grey.ptr<float>(y);
    for (int x = 0; x < grey.cols; ++x) g[x] = (p[x][0] + p[x][1] + p[x][2]) / 3 * p[x][3] + 1 - p[x][3];
  }
  return grey;
}

double animeinbet_chamfer(const cv::Mat& predicted, const cv::Mat& truth) {
  if (predicted.size() != truth.size()) throw InputError("tween scores: the inbetween and the true drawing differ in size");
  const cv::Mat p = line_art_grey(predicted) < kInkBelow, q = line_art_grey(truth) < kInkBelow;
  const double pixels = static_cast<double>(p.total()), diagonal = std::hypot(p.cols, p.rows);
  const double truth_to_predicted = summed_distance(q, p) / pixels / diagonal;
  const double predicted_to_truth = summed_distance(p, q) / pixels / diagonal;
  return 0.5 * (truth_to_predicted + predicted_to_truth) * 1e5;
}

}  // namespace celkit::pipeline
