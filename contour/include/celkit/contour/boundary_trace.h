#pragma once
// Silhouette contours as de Juan & Bodenheimer Sec. 4.2 builds them: start at a pixel on the
// edge of the silhouette and trace around it in clockwise order, every pixel in turn; then a
// normal at each contour point, pointing out of the shape. Every component and every hole is
// traced (a layer may have several pieces). The points are placed on the silhouette's true edge,
// the cracks between inside and outside pixels, so a surface through them separates the inside
// pixel centres from the outside ones exactly.
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace celkit::contour {

struct BoundarySample {
  cv::Point2d position;  // the middle of a crack between an inside pixel and an outside 4-neighbour
  cv::Point2d normal;    // unit, pointing out of the shape (into a hole, for a hole's contour)
};

struct Boundary {
  // In tracing order, clockwise on screen (x right, y down) for an outer contour; a boundary
  // pixel gives one sample per outside 4-neighbour it faces.
  std::vector<BoundarySample> samples;
  bool hole = false;
};

// Components (8-connected) smaller than this many pixels are noise, not shape, and are skipped.
inline constexpr int kMinComponentArea = 4;

// Whether the pixel nearest to p is inside the mask (false off the image).
bool inside_mask(const cv::Mat& mask, cv::Point2d p);

// The contours of a CV_8U mask (nonzero = inside). Empty if the mask is empty.
std::vector<Boundary> trace_boundaries(const cv::Mat& mask);

}  // namespace celkit::contour
