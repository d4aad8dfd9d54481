#pragma once
// Motion extraction between two frames of strokes (Noris et al. Sec. 3.3.1). Each frame is drawn
// as the distance field of its strokes, which closes the small gaps between sketchy strokes and
// gives the registration a smooth cue (as chamfer matching does), and the fields are registered
// coarse to fine. The paper registers with an as-rigid-as-possible control lattice (Sykora et
// al. 2009); celkit registers the same fields with its elastic registration (register/: a
// rigid pre-alignment, then Navier-Lame, coarse to fine), which the issue allows where it
// measures as good (the figures are in the README).
//
// User pins (the paper's drag-and-drop of a control point, fixed with a large weight as in Wang
// et al. 2008) move a point of frame 1 to where the user says it is in frame 2: the registered
// field is corrected by a sum of Gaussians about the pins whose weights make every pin hold
// exactly, so the field far from the pins is unchanged.
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <celkit/core/stroke_graph.h>

namespace celkit::calm {

struct MotionPin {
  cv::Point2d from, to;  // a point of frame 1, and where it is in frame 2 (px)
};

struct MotionOptions {
  // The distance (px) at which a stroke's field saturates: about the boil's amplitude and the
  // gaps between a sketch's strokes, a few line widths. Beyond it the field is flat and gives no
  // cue, so motions larger than the coarsest pyramid level can reach need a larger radius.
  double field_radius = 12.0;
  // The registration runs at 1/2^scale of the frame (the fields are smooth, so nothing of them
  // is lost), the motion scaled back up.
  int scale = 1;
  std::vector<MotionPin> pins;
  double pin_radius = 40.0;  // px: the reach of a pin's correction (its Gaussian's sigma)
};

// A frame's strokes as a distance field: 0 on the strokes rising to 1 at `radius` px and beyond,
// CV_32F of the frame's size (dark lines on white, the luminance the registration expects).
cv::Mat stroke_distance_field(const StrokeGraph& frame, double radius);

// Where each point of frame 1 is in frame 2: M(v) = v + motion(v), by bilinear sampling.
class MotionField {
 public:
  MotionField() = default;
  explicit MotionField(cv::Mat positions) : positions_(std::move(positions)) {}

  cv::Point2d operator()(cv::Point2d p) const;
  // D(M, F): every vertex of every stroke moved by the field, and every node with it.
  StrokeGraph deform(const StrokeGraph& frame) const;
  const cv::Mat& positions() const { return positions_; }  // CV_32FC2, frame 1's size

 private:
  cv::Mat positions_;
};

// M from frame 1 to frame 2. Throws InputError if the frames differ in size.
MotionField extract_motion(const StrokeGraph& frame_1, const StrokeGraph& frame_2, const MotionOptions& options = {});

}  // namespace celkit::calm
