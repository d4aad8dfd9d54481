#include <celkit/pipeline/evaluate_inbetween.h>

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/core/rgba.h>
#include <celkit/pipeline/inbetween_baselines.h>
#include <celkit/register/elastic_registration.h>

namespace celkit::pipeline {
namespace {

cv::Mat over_white(const cv::Mat& premultiplied) {
  std::vector<cv::Mat> c;
  cv::split(premultiplied, c);
  cv::Mat rgb;
  cv::merge(std::vector<cv::Mat>{c[0] + 1 - c[3], c[1] + 1 - c[3], c[2] + 1 - c[3]}, rgb);
  return rgb;
}

// The SSIM map of Wang et al. 2004 (K1 = 0.01, K2 = 0.03, dynamic range 1).
cv::Mat ssim_map(const cv::Mat& x, const cv::Mat& y) {
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  const auto blur = [](const cv::Mat& m) {
    cv::Mat out;
    cv::GaussianBlur(m, out, {11, 11}, 1.5);
    return out;
  };
  const cv::Mat mx = blur(x), my = blur(y);
  const cv::Mat sxx = blur(x.mul(x)) - mx.mul(mx), syy = blur(y.mul(y)) - my.mul(my), sxy = blur(x.mul(y)) - mx.mul(my);
  cv::Mat num = (2 * mx.mul(my) + c1).mul(2 * sxy + c2);
  cv::Mat den = (mx.mul(mx) + my.mul(my) + c1).mul(sxx + syy + c2);
  return num / den;
}

double mean_distance(const cv::Mat& from_edges, const cv::Mat& to_edges) {
  if (cv::countNonZero(from_edges) == 0 || cv::countNonZero(to_edges) == 0) return std::hypot(from_edges.cols, from_edges.rows);
  cv::Mat d;
  cv::distanceTransform(~to_edges, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return cv::mean(d, from_edges)[0];
}

cv::Mat edges(const cv::Mat& luma_image) {
  cv::Mat l8, e;
  luma_image.convertTo(l8, CV_8U, 255);
  cv::Canny(l8, e, 50, 150, 3, true);
  return e;
}

}  // namespace

InbetweenScores score_inbetween(const cv::Mat& predicted, const cv::Mat& truth) {
  if (predicted.size() != truth.size() || predicted.type() != CV_32FC4 || truth.type() != CV_32FC4) {
    throw InputError("inbetween scores: the inbetween and the true frame differ in size");
  }
  InbetweenScores s;
  cv::Mat pa, ta;
  cv::extractChannel(predicted, pa, 3), cv::extractChannel(truth, ta, 3);
  const cv::Mat ps = pa >= 0.5f, ts = ta >= 0.5f, region = ps | ts;
  s.iou = iou(ps, ts);
  const cv::Mat p = over_white(predicted), q = over_white(truth);
  const int n = cv::countNonZero(region);
  cv::Mat d2;
  cv::multiply(p - q, p - q, d2);
  const cv::Scalar sum = cv::sum(d2.setTo(cv::Scalar::all(0), ~region));
  const double mse = n ? (sum[0] + sum[1] + sum[2]) / (3.0 * n) : 0.0;
  s.psnr = mse > 0 ? 10 * std::log10(1 / mse) : 99.0;
  const cv::Mat lp = registration::luminance_over_white(predicted), lq = registration::luminance_over_white(truth);
  s.ssim = n ? cv::mean(ssim_map(lp, lq), region)[0] : 1.0;
  const cv::Mat ep = edges(lp), eq = edges(lq);
  s.edge_chamfer = 0.5 * (mean_distance(ep, eq) + mean_distance(eq, ep));
  return s;
}

std::vector<MethodScores> score_baselines(const cv::Mat& a, const cv::Mat& b, const cv::Mat& truth, double t) {
  return {{"nearest key", score_inbetween(nearest_key(a, b, t), truth)},
          {"cross-dissolve", score_inbetween(cross_dissolve(a, b, t), truth)},
          {"SDF blend + dissolve", score_inbetween(sdf_blend_dissolve(a, b, t), truth)},
          {"DIS flow midpoint", score_inbetween(flow_midpoint(a, b, t), truth)}};
}

InbetweenComparison compare_inbetween(const LayerKeyFiles& files, const std::filesystem::path& truth_path, double t,
                                      const RasterInbetweenOptions& options) {
  const LayerKeys keys = read_layer_keys(files);
  const cv::Mat truth_image = read_image(truth_path);
  if (truth_image.size() != keys.key_a.size()) {
    throw InputError(truth_path.string() + ": " + std::to_string(truth_image.cols) + "x" + std::to_string(truth_image.rows) +
                     ", but the keys are " + std::to_string(keys.key_a.cols) + "x" + std::to_string(keys.key_a.rows));
  }
  const RasterInbetween celkit(keys.key_a, keys.key_b, keys.layers_a, keys.layers_b, options, keys.edits);
  const cv::Mat truth = premultiply(straight_rgba(truth_image));
  InbetweenComparison c{files, truth_path, t, {}};
  c.methods.push_back({"celkit", score_inbetween(premultiply(straight_rgba(celkit.at(t).rgba)), truth)});
  for (auto& baseline : score_baselines(keys.key_a, keys.key_b, truth, t)) c.methods.push_back(std::move(baseline));
  return c;
}

nlohmann::json to_json(const std::vector<MethodScores>& methods) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [method, s] : methods)
    list.push_back({{"method", method}, {"iou", s.iou}, {"psnr_db", s.psnr}, {"ssim", s.ssim}, {"edge_chamfer_px", s.edge_chamfer}});
  return list;
}

nlohmann::json to_json(const InbetweenComparison& c) {
  return {{"key_a", c.keys.key_a.string()}, {"key_b", c.keys.key_b.string()}, {"truth", c.truth.string()}, {"t", c.t},
          {"methods", to_json(c.methods)}};
}

}  // namespace celkit::pipeline
