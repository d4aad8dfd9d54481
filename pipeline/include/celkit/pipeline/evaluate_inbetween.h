#pragma once
// Scoring a raster inbetween against the true frame held out between the keys.
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace celkit::pipeline {

struct InbetweenScores {
  double iou = 0;           // silhouettes (alpha >= 1/2)
  double psnr = 0;          // dB, RGB over white, inside the union of the silhouettes (99 if identical)
  double ssim = 0;          // luma over white, 11x11 Gaussian window (sigma 1.5), mean inside the union
  double edge_chamfer = 0;  // px, mean of both ways between the Canny edges of the lumas over white
};

// Both images premultiplied RGBA CV_32FC4 of one size. Throws InputError if they differ.
InbetweenScores score_inbetween(const cv::Mat& predicted, const cv::Mat& truth);

// The baselines of inbetween_baselines.h at t, each scored against the truth (premultiplied):
// nearest key, cross-dissolve, SDF blend + dissolve, DIS flow midpoint, in that order.
struct MethodScores {
  std::string method;
  InbetweenScores scores;
};
std::vector<MethodScores> score_baselines(const cv::Mat& key_a, const cv::Mat& key_b, const cv::Mat& truth, double t);

}  // namespace celkit::pipeline
