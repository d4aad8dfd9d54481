#pragma once
// A vector key for `celkit tween`, from any of the three forms a user has: a stroke-graph JSON
// (celkit vectorize's output), an SVG of centrelines (each path a stroke, ends within 1.5 px one
// node), or a raster scan of line art (vectorized on the way, BetweenIT Sec. 3.1).
#include <filesystem>
#include <optional>

#include <opencv2/core/mat.hpp>

#include <celkit/core/stroke_graph.h>
#include <celkit/tween/skeletal_interpolation.h>
#include <celkit/tween/tween_edits.h>

namespace celkit::pipeline {

inline constexpr double kSvgStrokeThickness = 2.0;  // px: SVG centrelines carry no width here
// An SVG key of more paths than this is refused: joining their ends into nodes compares every
// end with every node, and no drawn key has so many strokes.
inline constexpr std::size_t kMaxSvgKeyPaths = 20000;

// By extension: .json, .svg, anything else an image. Throws InputError naming the file.
StrokeGraph read_tween_key(const std::filesystem::path& path);
// Whether read_tween_key reads `path` as a raster scan.
bool is_scan_key(const std::filesystem::path& path);

// The edits' breakdown key, if they name one (read like the keys), else nullopt. Throws
// InputError naming the file if it is not of the keys' size.
std::optional<StrokeGraph> read_breakdown_key(const tween::TweenEdits& edits, const StrokeGraph& key);

// The skeletons for skeletal interpolation: key A's from `skeleton_a`, key B's from `skeleton_b`
// if given (else fitted later), and the edits' attachments. nullopt if `skeleton_a` is empty.
// Throws InputError naming the file and the id: key B's skeleton with other ids, an attachment to
// a stroke key A does not have or to a missing bone, anything read_skeleton refuses.
std::optional<tween::SkeletalOptions> read_skeletons(const std::filesystem::path& skeleton_a,
                                                     const std::filesystem::path& skeleton_b, const StrokeGraph& key_a,
                                                     const tween::TweenEdits& edits,
                                                     const std::filesystem::path& edits_path);

// SVG centrelines as a stroke graph of the viewBox's size (rounded), validated (the stroke
// graph's limits: 100 megapixels, coordinates within 1e6 px).
StrokeGraph stroke_graph_from_svg(const std::filesystem::path& path, double thickness = kSvgStrokeThickness);

}  // namespace celkit::pipeline
