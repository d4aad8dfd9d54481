#pragma once
// The contour stage's part of an edits file (README.md, "File formats"; Sec. 4.2 guidance):
//   {"layers": {"1": {"icp_pairs": [[[xa, ya], [xb, yb]], ...],
//                     "constraints": [{"t": 0.5, "point": [x, y]}, ...]}}}
// icp_pairs: the same feature on key A and on key B (at least 2 pairs), for the rigid alignment.
// constraints: points the inbetween at time t must pass through, in image coordinates.
// Other top-level fields (the stroke stages' edits) are ignored here.
#include <filesystem>
#include <map>
#include <vector>

#include <opencv2/core/types.hpp>

namespace celkit::contour {

// User guidance for one layer (Sec. 4.2): feature-point pairs for the rigid alignment (the same
// feature at a[i] on key A and b[i] on key B), and constraint points the inbetween at time t
// must pass through (in that inbetween's image coordinates).
struct LayerEdits {
  std::vector<cv::Point2d> pairs_a, pairs_b;
  struct Constraint {
    cv::Point2d position;
    double t = 0.5;
  };
  std::vector<Constraint> constraints;
};

// Throws InputError naming the file and the field at fault.
std::map<int, LayerEdits> read_layer_edits(const std::filesystem::path& path);

}  // namespace celkit::contour
