#pragma once
// The contour stage's part of an edits file (DESIGN.md, "Formats"; Sec. 4.2 guidance):
//   {"layers": {"1": {"icp_pairs": [[[xa, ya], [xb, yb]], ...],
//                     "constraints": [{"t": 0.5, "point": [x, y]}, ...]}}}
// icp_pairs: the same feature on key A and on key B (at least 2 pairs), for the rigid alignment.
// constraints: points the inbetween at time t must pass through, in image coordinates.
// Other top-level fields (the stroke stages' edits) are ignored here.
#include <filesystem>
#include <map>

#include "celkit/contour/layer_inbetween.h"

namespace celkit::contour {

// Throws InputError naming the file and the field at fault.
std::map<int, LayerEdits> read_layer_edits(const std::filesystem::path& path);

}  // namespace celkit::contour
