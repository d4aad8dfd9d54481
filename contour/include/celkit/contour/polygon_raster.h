#pragma once
// Filling closed polygons (the slices) into a silhouette, by the even-odd rule, so holes and
// nested pieces come out right whatever their orientation.
#include <vector>

#include <opencv2/core/mat.hpp>

#include <celkit/contour/mesh_slicer.h>

namespace celkit::contour {

// CV_8U, 255 where the pixel's centre (x, y) lies inside an odd number of polygons. Pixel
// centres are sampled exactly (OpenCV's fillPoly also paints every pixel an edge touches, which
// would bias every area outward by half a pixel of perimeter).
cv::Mat rasterize_polygons(const std::vector<Polygon>& polygons, cv::Size size);

// CV_32F in [0, 1]: the fraction of each pixel inside the polygons (even-odd), sampled at
// n x n points per pixel - the antialiased silhouette.
cv::Mat polygon_coverage(const std::vector<Polygon>& polygons, cv::Size size, int n = 4);

}  // namespace celkit::contour
