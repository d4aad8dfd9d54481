#include <celkit/pipeline/tween_keys.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/core/svg_polylines.h>
#include <celkit/vectorize/vectorizer.h>

namespace celkit::pipeline {
namespace {

constexpr double kEndMerge = 1.5;  // px: polyline ends this close are one node

}  // namespace

StrokeGraph stroke_graph_from_svg(const std::filesystem::path& path, double thickness) {
  const SvgPolylines svg = read_svg_polylines(path);
  if (svg.polylines.size() > kMaxSvgKeyPaths) {
    throw InputError(path.string() + ": " + std::to_string(svg.polylines.size()) + " paths, over the limit of " +
                     std::to_string(kMaxSvgKeyPaths) + " for a key");
  }
  StrokeGraph g;
  g.width = static_cast<int>(std::lround(svg.view_box.width));
  g.height = static_cast<int>(std::lround(svg.view_box.height));
  const auto node_at = [&](cv::Point2d p) {
    for (auto& n : g.nodes)
      if (cv::norm(n.position - p) <= kEndMerge) return n.id;
    g.nodes.push_back({static_cast<int>(g.nodes.size()), p, {}});
    return g.nodes.back().id;
  };
  for (std::size_t i = 0; i < svg.polylines.size(); ++i) {
    std::vector<cv::Point2d> line;
    for (const cv::Point2d& p : svg.polylines[i]) line.push_back(svg_to_pixel(svg, p, cv::Size2d(g.width, g.height)));
    if (svg.closed[i] && cv::norm(line.front() - line.back()) > 1e-9) line.push_back(line.front());
    if (line.size() < 2) continue;
    Stroke s;
    s.id = static_cast<int>(g.strokes.size());
    s.from = node_at(line.front());
    s.to = svg.closed[i] ? s.from : node_at(line.back());
    for (const auto& p : line) s.points.push_back({p, thickness});
    g.strokes.push_back(std::move(s));
  }
  if (g.strokes.empty()) throw InputError(path.string() + ": no centrelines in this SVG");
  g.order_strokes_ccw();
  try {
    g.validate();
  } catch (const InputError& e) {
    throw InputError(path.string() + ": " + e.what());
  }
  return g;
}

std::optional<tween::SkeletalOptions> read_skeletons(const std::filesystem::path& skeleton_a,
                                                     const std::filesystem::path& skeleton_b, const StrokeGraph& key_a,
                                                     const tween::TweenEdits& edits,
                                                     const std::filesystem::path& edits_path) {
  if (skeleton_a.empty()) {
    if (!skeleton_b.empty()) throw InputError(skeleton_b.string() + ": key B's skeleton needs key A's (--skeleton-a)");
    return std::nullopt;
  }
  tween::SkeletalOptions o{tween::read_skeleton(skeleton_a), std::nullopt, edits.attach};
  if (o.a.bones.empty()) throw InputError(skeleton_a.string() + ": the skeleton has no bones");
  if (!skeleton_b.empty()) {
    o.b = tween::read_skeleton(skeleton_b);
    tween::check_same_rig(o.a, *o.b, skeleton_b);
  }
  for (const auto& [stroke, bones] : o.attach) {
    const int id = stroke;  // clang 14 cannot capture a structured binding
    if (!std::any_of(key_a.strokes.begin(), key_a.strokes.end(), [id](const Stroke& s) { return s.id == id; })) {
      throw InputError(edits_path.string() + ": attach: key A has no stroke " + std::to_string(stroke));
    }
    for (const std::string& bone : bones) {
      if (o.a.bone_index(bone) < 0) {
        throw InputError(edits_path.string() + ": attach: stroke " + std::to_string(stroke) + " names the bone \"" + bone +
                         "\", which " + skeleton_a.string() + " does not have");
      }
    }
  }
  return o;
}

bool is_scan_key(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  return ext != ".json" && ext != ".svg";
}

StrokeGraph read_tween_key(const std::filesystem::path& path) {
  if (path.extension() == ".json") return read_stroke_graph(path);
  if (path.extension() == ".svg") return stroke_graph_from_svg(path);
  StrokeGraph g = vectorize::vectorize_image(read_image(path));
  if (g.strokes.empty()) throw InputError(path.string() + ": no line art found in this image");
  return g;
}

std::optional<StrokeGraph> read_breakdown_key(const tween::TweenEdits& edits, const StrokeGraph& key) {
  if (edits.breakdown_key.empty()) return std::nullopt;
  StrokeGraph g = read_tween_key(edits.breakdown_key);
  if (g.width != key.width || g.height != key.height) {
    throw InputError(edits.breakdown_key.string() + ": the breakdown key is " + std::to_string(g.width) + "x" +
                     std::to_string(g.height) + ", the keys " + std::to_string(key.width) + "x" +
                     std::to_string(key.height));
  }
  return g;
}

}  // namespace celkit::pipeline
