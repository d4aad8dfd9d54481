#pragma once
// User labels for training (de Juan & Bodenheimer Sec. 3: "the user selects pixels from one or
// several reference images, labels each selection as part of the character (1) or part of the
// background (-1)"). Two file forms (README, "Formats"):
//  - a scribble image the size of its frame: pure red = character, pure blue = background,
//    any other colour unlabelled;
//  - JSON {"frame": path, "character": [[x,y],..], "background": [[x,y],..]}, pixel
//    coordinates (x right, y down); "frame" is relative to the JSON file's folder and optional.
#include <filesystem>
#include <vector>

#include <opencv2/core/types.hpp>

namespace celkit::segment {

struct FrameLabels {
  std::filesystem::path frame;            // the frame named by a JSON label file; else empty
  std::vector<cv::Point> character;       // pixels labelled character (+1)
  std::vector<cv::Point> background;      // pixels labelled background (-1)
};

// Reads a label file of either form (JSON if the extension is .json). `frame_size` is the size
// of the frame the labels belong to, or empty if not known yet (JSON naming its own frame).
// Throws InputError naming the file: unreadable, a scribble of another size, a point outside the
// frame, or no labelled pixel at all.
FrameLabels read_labels(const std::filesystem::path& path, cv::Size frame_size = {});

}  // namespace celkit::segment
