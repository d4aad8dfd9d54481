#pragma once
// SVG path data (the `d` attribute, SVG 1.1 Sec. 8.3) flattened into polylines: every command,
// absolute and relative - moveto, lineto, H, V, cubic C and smooth S, quadratic Q and smooth T,
// elliptical arc A (endpoint parameterisation converted to centre form as the specification's
// Appendix F.6.5 and F.6.6 give, radii too small to reach scaled up) and closepath Z. Curves are
// sampled at most `step` units apart, measured after the transform.
#include <cstddef>
#include <string>
#include <vector>

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

namespace celkit {

// What an SVG may hold: coordinates (and the viewBox) within 1e6 units, and 20 million points once
// its curves are flattened. Beyond them a file is malformed, not a drawing.
inline constexpr double kMaxSvgCoordinate = 1e6;
inline constexpr std::size_t kMaxSvgPoints = 20'000'000;

struct SvgSubpath {
  std::vector<cv::Point2d> points;
  bool closed = false;  // ended with Z (its last point is its first)
};

// `transform` maps the path's coordinates to the drawing's (the 2x3 matrix [a c e; b d f] of
// SVG's matrix(a b c d e f)); `points` counts the points made so far over a file, against
// kMaxSvgPoints. Subpaths of fewer than two points are dropped. Throws InputError (a message
// without the file's name) for a command outside SVG's, a coordinate beyond kMaxSvgCoordinate or
// not finite, or too many points.
std::vector<SvgSubpath> flatten_path_data(const std::string& data, const cv::Matx23d& transform, double step,
                                          std::size_t& points);

}  // namespace celkit
