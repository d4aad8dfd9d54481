#pragma once
// Frames of a sequence on disk: image files in a folder, in name order (frame_0001 < frame_0002).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace celkit {

// True for the extensions celkit treats as frames (png, tif, tiff, jpg, jpeg, exr, dpx, bmp, tga).
bool has_image_extension(const std::filesystem::path& path);

// The frame files directly in `dir`, sorted by name. Throws InputError if `dir` is not a folder.
std::vector<std::filesystem::path> list_frames(const std::filesystem::path& dir);

// Frames named on a command line: a folder gives its frames, an argument with a wildcard
// (* ? [) is expanded like a shell glob (sorted), anything else is taken as a file.
// Throws InputError if a folder or pattern yields no frame.
std::vector<std::filesystem::path> expand_frame_arguments(const std::vector<std::string>& arguments);

// The frames before and after `frame` in its folder (same extension), if there are any.
struct AdjacentFrames {
  std::optional<std::filesystem::path> previous, next;
};
AdjacentFrames adjacent_frames(const std::filesystem::path& frame);

}  // namespace celkit
