#pragma once
// Reading the centrelines of an SVG drawing (the ground truth of the vectorization data sets,
// and vector keys drawn in any editor): every drawn path and basic shape (line, polyline,
// polygon, rect, circle, ellipse) as polylines, curves and arcs flattened (svg_path_data.h), in
// the outermost viewBox's units. The document is parsed as XML (expat); each element's
// transform list (matrix, translate, scale, rotate, skewX, skewY) composes with its groups'.
// What is not drawn is left out: <defs>, <symbol>, <clipPath>, <mask>, <marker>, <pattern> and
// elements with display none. Styles, text and images carry no centrelines and are ignored;
// <use> (a reference to a drawn element elsewhere) is refused.
#include <filesystem>
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/core/svg_path_data.h>

namespace celkit {

struct SvgPolylines {
  cv::Point2d view_origin;                          // the viewBox's min-x and min-y
  cv::Size2d view_box;                              // the viewBox's width and height
  std::vector<std::vector<cv::Point2d>> polylines;  // one per subpath, in viewBox units
  std::vector<bool> closed;                         // whether each subpath is closed (Z, or a closed shape)
};

// Curves are flattened to segments of at most `step` viewBox units. Without a viewBox the
// document's width and height (px, or pt, pc, mm, cm, in converted to px) are the user space.
// Throws InputError naming the file for a missing file, a document that is not XML or has no
// <svg>, no usable viewBox or size, a path command or transform outside SVG's, a <use>, or
// beyond the limits of svg_path_data.h.
SvgPolylines read_svg_polylines(const std::filesystem::path& path, double step = 0.5);

// A point in viewBox units on a raster of `size` whose viewBox covers it edge to edge, in
// celkit's pixel coordinates (pixel centres at integers). An SVG's user space has the pixels'
// edges at integers, so a viewBox "0 0 W H" over a W x H raster puts pixel (0, 0)'s centre at
// (0.5, 0.5): x_pixel = (x - min_x) * width / viewBox width - 0.5. celkit's own SVGs say
// viewBox "-0.5 -0.5 W H" and map to their coordinates unchanged.
cv::Point2d svg_to_pixel(const SvgPolylines& svg, cv::Point2d p, cv::Size2d size);

}  // namespace celkit
