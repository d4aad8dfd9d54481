#include <celkit/pipeline/evaluate_tween.h>

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/key_ink.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/pipeline/tween_keys.h>
#include <celkit/pipeline/tween_job.h>
#include <celkit/tween/segmented_tween.h>

namespace celkit::pipeline {
namespace {

constexpr float kInkBelow = 0.99f;

// The report's rows.
constexpr const char* kSkeletal = "celkit (skeletal)";
constexpr const char* kSpiral = "betweenit + spiral";
constexpr const char* kLinear = "betweenit + linear";
constexpr const char* kKortCoons = "kort + coons";
constexpr const char* kKortLinear = "kort + linear";
constexpr const char* kKortSkeletal = "kort + skeletal";

// The sum over `from` ink pixels of the distance to the nearest `to` ink pixel.
double summed_distance(const cv::Mat& from, const cv::Mat& to) {
  if (cv::countNonZero(to) == 0) return cv::countNonZero(from) * std::hypot(from.cols, from.rows);
  cv::Mat d;
  cv::distanceTransform(~to, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return cv::sum(d.setTo(0, ~from))[0];
}

// A key as line art for the raster baselines: the scan itself, or the vector key drawn.
cv::Mat key_raster(const std::filesystem::path& path, const StrokeGraph& graph) {
  return line_art_grey(is_scan_key(path) ? read_image(path) : render_line_art(graph));
}

}  // namespace

double animeinbet_chamfer(const cv::Mat& predicted, const cv::Mat& truth) {
  if (predicted.size() != truth.size()) throw InputError("tween scores: the inbetween and the true drawing differ in size");
  const cv::Mat p = line_art_grey(predicted) < kInkBelow, q = line_art_grey(truth) < kInkBelow;
  const double pixels = static_cast<double>(p.total()), diagonal = std::hypot(p.cols, p.rows);
  const double truth_to_predicted = summed_distance(q, p) / pixels / diagonal;
  const double predicted_to_truth = summed_distance(p, q) / pixels / diagonal;
  return 0.5 * (truth_to_predicted + predicted_to_truth) * 1e5;
}

TweenComparison compare_tween(const std::filesystem::path& key_a, const std::filesystem::path& key_b,
                              const std::filesystem::path& truth_path, double t, const std::filesystem::path& edits_path,
                              const std::filesystem::path& skeleton_a, const std::filesystem::path& skeleton_b,
                              const TweenMethods& methods) {
  const StrokeGraph ka = read_tween_key(key_a), kb = read_tween_key(key_b);
  const cv::Mat truth = read_image(truth_path);
  if (truth.cols != ka.width || truth.rows != ka.height || kb.width != ka.width || kb.height != ka.height) {
    throw InputError(truth_path.string() + ": " + std::to_string(truth.cols) + "x" + std::to_string(truth.rows) +
                     ", but the keys are " + std::to_string(ka.width) + "x" + std::to_string(ka.height) + " and " +
                     std::to_string(kb.width) + "x" + std::to_string(kb.height));
  }
  const tween::TweenEdits edits = edits_path.empty() ? tween::TweenEdits{} : tween::read_tween_edits(edits_path);
  const std::optional<StrokeGraph> breakdown = read_breakdown_key(edits, ka);
  const StrokeGraph* bd = breakdown ? &*breakdown : nullptr;
  const cv::Mat ra = key_raster(key_a, ka), rb = key_raster(key_b, kb);
  cv::Mat dissolve;
  cv::addWeighted(ra, 1 - t, rb, t, 0, dissolve);
  TweenComparison c;
  c.key_a = key_a, c.key_b = key_b, c.truth = truth_path, c.t = t;
  c.strokes_a = ka.strokes.size(), c.strokes_b = kb.strokes.size();
  c.dissolve = animeinbet_chamfer(dissolve, truth);
  c.nearest = animeinbet_chamfer(t < 0.5 ? ra : rb, truth);
  const bool scans = is_scan_key(key_a) && is_scan_key(key_b);
  // The inbetween's strokes drawn, and (from scans) drawn with the scans' ink under `method`.
  const auto score = [&](const char* method, const TracedInbetween& inbetween) {
    if (scans) c.key_ink[method] = animeinbet_chamfer(draw_with_key_ink(inbetween, ra, rb, t), truth);
    return animeinbet_chamfer(render_line_art(inbetween.graph), truth);
  };
  if (methods.betweenit) {
    tween::TweenOptions skeletal, linear;
    skeletal.skeletal = read_skeletons(skeleton_a, skeleton_b, ka, edits, edits_path);
    linear.linear = true;
    const tween::SegmentedTween ours(ka, kb, {}, edits, bd), straight(ka, kb, linear, edits, bd);
    c.betweenit = true, c.matched = ours.direct().matching().matches().size();
    c.celkit = score(kSpiral, ours.traced(t));
    c.linear = score(kLinear, straight.traced(t));
    if (skeletal.skeletal) c.skeletal = score(kSkeletal, tween::SegmentedTween(ka, kb, skeletal, edits, bd).traced(t));
  }
  if (methods.kort) {
    kort::KortTweenOptions o;
    o.matching.seed = methods.seed;
    o.matching.translation_scale = methods.translation_unit;
    o = kort_options(o, edits, edits_path);
    o.matching.key_a = key_a.string(), o.matching.key_b = key_b.string();
    const kort::KortTween coons(ka, kb, o);
    for (const Stroke& s : ka.strokes) c.kort_matched += coons.matching().partner_of_stroke(s.id).has_value();
    o.linear = true;
    c.kort_coons = score(kKortCoons, coons.traced(t));
    c.kort_linear = score(kKortLinear, kort::KortTween(ka, kb, o).traced(t));
    o.linear = false, o.skeletal = read_skeletons(skeleton_a, skeleton_b, ka, edits, edits_path);
    if (o.skeletal) c.kort_skeletal = score(kKortSkeletal, kort::KortTween(ka, kb, o).traced(t));
  }
  return c;
}

std::vector<std::pair<std::string, double>> TweenComparison::methods() const {
  std::vector<std::pair<std::string, double>> rows;
  if (skeletal) rows.emplace_back(kSkeletal, *skeletal);
  if (betweenit) rows.insert(rows.end(), {{kSpiral, celkit}, {kLinear, linear}});
  if (kort_coons) rows.insert(rows.end(), {{kKortCoons, *kort_coons}, {kKortLinear, *kort_linear}});
  if (kort_skeletal) rows.emplace_back(kKortSkeletal, *kort_skeletal);
  rows.insert(rows.end(), {{"cross-dissolve", dissolve}, {"nearest key", nearest}});
  return rows;
}

nlohmann::json to_json(const TweenComparison& c) {
  nlohmann::json doc = {{"key_a", c.key_a.string()}, {"key_b", c.key_b.string()}, {"truth", c.truth.string()}, {"t", c.t},
                        {"strokes_a", c.strokes_a}, {"strokes_b", c.strokes_b}, {"matched", c.matched}};
  if (c.kort_coons) doc["kort_matched"] = c.kort_matched;
  for (const auto& [method, cd] : c.methods()) {
    nlohmann::json row = {{"method", method}, {"chamfer_x1e5", cd}};
    if (const auto ink = c.key_ink.find(method); ink != c.key_ink.end()) row["key_ink_chamfer_x1e5"] = ink->second;
    doc["methods"].push_back(row);
  }
  return doc;
}

}  // namespace celkit::pipeline
