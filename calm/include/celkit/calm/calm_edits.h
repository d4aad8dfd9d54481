#pragma once
// User guidance for `celkit calm` (the edits format in README.md), one JSON file:
//   {"pins": [{"from_frame": "frame_0000", "to_frame": "frame_0007",   two consecutive
//              "from": [x, y], "to": [x, y]}, ...]}                    representative frames' stems:
//                                                                      a point of the first, and
//                                                                      where it is in the second
// The pins fix the motion where the registration went astray (Noris et al. Sec. 3.3.1, the
// drag-and-drop of a control point). Its own library (celkit::calm_formats), so that its readers
// need not build the registration.
#include <filesystem>
#include <string>
#include <vector>

#include <celkit/calm/motion_extraction.h>

namespace celkit::calm {

struct FramePin {
  std::string from_frame, to_frame;  // stems
  MotionPin pin;
};

// Throws InputError naming the file and the fault: not JSON, a pin without its frames or points,
// a coordinate that is not a finite number within kMaxStrokeCoordinate.
std::vector<FramePin> read_calm_edits(const std::filesystem::path& path);

}  // namespace celkit::calm
