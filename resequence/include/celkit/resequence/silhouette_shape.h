#pragma once
// A library frame's silhouette as the frame index compares it (the Hausdorff distance between
// silhouettes, "as applied in [dJB04]", de Juan & Bodenheimer Sec. 4.3): its outline pixels and
// the distance to its outline everywhere in the library's frame of work, at a reduced scale.
//
// Frames are compared where they stand, not aligned first. A re-sequenced clip shows the frames
// where the library has them, so the jump a viewer sees between two frames includes their
// displacement; an aligned distance would call a frame that stands elsewhere a smooth step.
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace celkit::resequence {

// Where shapes are made: the part of the frame that holds every silhouette, and the scale.
struct ShapeFrame {
  cv::Rect region;    // frame pixels (y down) holding every silhouette, with a margin
  double scale = 1;   // shape pixels per frame pixel
  int grid = 24;      // the descriptor samples a grid x grid lattice over the region
};

// The shape frame for silhouettes within `bounds` (frame pixels): the longer side of the region
// becomes `side` pixels (never enlarged).
ShapeFrame shape_frame(cv::Rect bounds, int side = 256, int grid = 24);

struct SilhouetteShape {
  std::vector<cv::Point> outline;   // outline pixels in shape pixels (4-connected edge)
  cv::Mat distance;                 // CV_16U over the region, 1/16 shape px: distance to the outline
  std::vector<std::uint8_t> descriptor;  // the distance at the grid's points, frame px, rounded, capped 255
  bool empty() const { return outline.empty(); }
};

// The shape of `mask` (CV_8U, nonzero inside, frame size); pixels outside frame.region are not
// seen. An empty mask gives an empty shape.
SilhouetteShape silhouette_shape(const cv::Mat& mask, const ShapeFrame& frame);

// The symmetric Hausdorff distance between the outlines, in frame pixels. Infinity if exactly
// one is empty, 0 if both are.
double hausdorff(const SilhouetteShape& a, const SilhouetteShape& b, const ShapeFrame& frame);

// A lower bound of hausdorff(a, b) from the descriptors alone, frame pixels: the distance to an
// outline changes by at most the Hausdorff distance between outlines at any point, so the
// largest difference on the grid, less its rounding, cannot exceed it.
double hausdorff_lower_bound(const SilhouetteShape& a, const SilhouetteShape& b);

}  // namespace celkit::resequence
