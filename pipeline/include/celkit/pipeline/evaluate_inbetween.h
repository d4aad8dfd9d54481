#pragma once
// Scoring a raster inbetween against the true frame held out between the keys.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>
#include <opencv2/core/mat.hpp>

#include <celkit/pipeline/layer_keys.h>
#include <celkit/pipeline/raster_inbetween.h>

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

// `celkit eval inbetween`: celkit's raster inbetween at t and the baselines, in one run, scored
// against the true frame (a cutout the keys' size; InputError naming it otherwise).
struct InbetweenComparison {
  LayerKeyFiles keys;
  std::filesystem::path truth;
  double t = 0.5;
  std::vector<MethodScores> methods;  // celkit first, then score_baselines' order
};
InbetweenComparison compare_inbetween(const LayerKeyFiles& keys, const std::filesystem::path& truth, double t,
                                      const RasterInbetweenOptions& options = {});

// [{"method", "iou", "psnr_db", "ssim", "edge_chamfer_px"}, ...]
nlohmann::json to_json(const std::vector<MethodScores>& methods);

// {"key_a", "key_b", "truth", "t", "methods": [...]}
nlohmann::json to_json(const InbetweenComparison& comparison);

}  // namespace celkit::pipeline
