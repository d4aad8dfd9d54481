#include <celkit/core/frame_sequence.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

#include <glob.h>

#include <celkit/core/error.h>

namespace celkit {
namespace fs = std::filesystem;

bool has_image_extension(const fs::path& path) {
  static constexpr std::array<std::string_view, 9> kExtensions{".png", ".tif", ".tiff", ".jpg", ".jpeg",
                                                               ".exr", ".dpx", ".bmp", ".tga"};
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end();
}

std::vector<fs::path> list_frames(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a folder");
  std::vector<fs::path> frames;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && !name.starts_with(".") && has_image_extension(entry.path()))
      frames.push_back(entry.path());
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

std::vector<fs::path> expand_frame_arguments(const std::vector<std::string>& arguments) {
  std::vector<fs::path> frames;
  for (const std::string& argument : arguments) {
    std::error_code ec;
    if (fs::is_directory(argument, ec)) {
      const auto listed = list_frames(argument);
      if (listed.empty()) throw InputError(argument + ": folder holds no image files");
      frames.insert(frames.end(), listed.begin(), listed.end());
    } else if (argument.find_first_of("*?[") != std::string::npos) {
      glob_t matches{};
      const int status = ::glob(argument.c_str(), 0, nullptr, &matches);
      for (std::size_t i = 0; status == 0 && i < matches.gl_pathc; ++i) frames.emplace_back(matches.gl_pathv[i]);
      ::globfree(&matches);
      if (status != 0) throw InputError(argument + ": pattern matches no file");
    } else {
      frames.emplace_back(argument);
    }
  }
  return frames;
}

AdjacentFrames adjacent_frames(const fs::path& frame) {
  AdjacentFrames adjacent;
  std::vector<fs::path> siblings;
  for (const fs::path& p : list_frames(frame.has_parent_path() ? frame.parent_path() : fs::path(".")))
    if (p.extension() == frame.extension()) siblings.push_back(p);
  const auto it = std::find_if(siblings.begin(), siblings.end(),
                               [&](const fs::path& p) { return p.filename() == frame.filename(); });
  if (it == siblings.end()) return adjacent;
  if (it != siblings.begin()) adjacent.previous = *(it - 1);
  if (it + 1 != siblings.end()) adjacent.next = *(it + 1);
  return adjacent;
}

}  // namespace celkit
