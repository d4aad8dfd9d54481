#pragma once
// Reading the centrelines of an SVG drawing (the ground truth of the vectorization data sets):
// every <path> as a polyline, cubic Béziers flattened. This reads the subset such files use -
// path commands M, L, C, H, V, Z in absolute or relative form, and a translate() or matrix()
// transform on the path - not SVG in general (no groups' transforms, arcs or styles).
#include <cstddef>
#include <filesystem>
#include <vector>

#include <opencv2/core/types.hpp>

namespace celkit {

struct SvgPolylines {
  cv::Point2d view_origin;                          // the viewBox's min-x and min-y
  cv::Size2d view_box;                              // the viewBox's width and height
  std::vector<std::vector<cv::Point2d>> polylines;  // one per subpath, in viewBox units
  std::vector<bool> closed;                         // whether each subpath ended with Z
};

// What an SVG may hold: coordinates (and the viewBox) within 1e6 units, and 20 million points once
// its curves are flattened. Beyond them a file is malformed, not a drawing.
inline constexpr double kMaxSvgCoordinate = 1e6;
inline constexpr std::size_t kMaxSvgPoints = 20'000'000;

// Béziers are flattened to segments of at most `step` viewBox units. Throws InputError naming the
// file for a missing file, no viewBox, a path command outside the subset, or beyond the limits.
SvgPolylines read_svg_polylines(const std::filesystem::path& path, double step = 0.5);

// A point in viewBox units on a raster of `size` whose viewBox covers it edge to edge, in
// celkit's pixel coordinates (pixel centres at integers). An SVG's user space has the pixels'
// edges at integers, so a viewBox "0 0 W H" over a W x H raster puts pixel (0, 0)'s centre at
// (0.5, 0.5): x_pixel = (x - min_x) * width / viewBox width - 0.5. celkit's own SVGs say
// viewBox "-0.5 -0.5 W H" and map to their coordinates unchanged.
cv::Point2d svg_to_pixel(const SvgPolylines& svg, cv::Point2d p, cv::Size2d size);

}  // namespace celkit
