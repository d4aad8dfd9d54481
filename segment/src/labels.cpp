#include <celkit/segment/labels.h>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>

namespace celkit::segment {
namespace fs = std::filesystem;
namespace {

template <typename T>
void collect_scribble(const cv::Mat& image, FrameLabels& labels) {
  const T full = static_cast<T>(full_scale(image.depth()));
  const int channels = image.channels();
  for (int y = 0; y < image.rows; ++y) {
    const T* row = image.ptr<T>(y);
    for (int x = 0; x < image.cols; ++x) {
      const T* p = row + x * channels;
      if (channels == 4 && p[3] != full) continue;  // transparent: unlabelled
      if (p[0] == full && p[1] == 0 && p[2] == 0) labels.character.emplace_back(x, y);
      if (p[0] == 0 && p[1] == 0 && p[2] == full) labels.background.emplace_back(x, y);
    }
  }
}

FrameLabels read_scribble(const fs::path& path, cv::Size frame_size) {
  const cv::Mat image = read_image(path, [&](const ImageHeader& header) {
    if (header.channels < 3) throw InputError(path.string() + ": a scribble must be an RGB image");
    if (!frame_size.empty() && header.size != frame_size)
      throw InputError(path.string() + ": scribble is " + std::to_string(header.size.width) + "x" +
                       std::to_string(header.size.height) + " but its frame is " +
                       std::to_string(frame_size.width) + "x" + std::to_string(frame_size.height));
  });
  FrameLabels labels;
  switch (image.depth()) {
    case CV_8U: collect_scribble<std::uint8_t>(image, labels); break;
    case CV_16U: collect_scribble<std::uint16_t>(image, labels); break;
    default: collect_scribble<float>(image, labels); break;
  }
  return labels;
}

std::vector<cv::Point> read_points(const nlohmann::json& doc, const char* key, const fs::path& path) {
  std::vector<cv::Point> points;
  if (!doc.contains(key)) return points;
  if (!doc[key].is_array()) throw InputError(path.string() + ": \"" + key + "\" must be a list of [x, y]");
  for (const auto& p : doc[key]) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(path.string() + ": \"" + key + "\" holds an entry that is not [x, y]");
    points.emplace_back(static_cast<int>(std::lround(p[0].get<double>())),
                        static_cast<int>(std::lround(p[1].get<double>())));
  }
  return points;
}

FrameLabels read_points_file(const fs::path& path) {
  const nlohmann::json doc = read_json(path);
  if (!doc.is_object()) throw InputError(path.string() + ": label JSON must be an object");
  FrameLabels labels;
  if (doc.contains("frame")) {
    if (!doc["frame"].is_string()) throw InputError(path.string() + ": \"frame\" must be a path");
    labels.frame = path.parent_path() / doc["frame"].get<std::string>();
  }
  labels.character = read_points(doc, "character", path);
  labels.background = read_points(doc, "background", path);
  return labels;
}

}  // namespace

FrameLabels read_labels(const fs::path& path, cv::Size frame_size) {
  FrameLabels labels = path.extension() == ".json" ? read_points_file(path) : read_scribble(path, frame_size);
  if (labels.character.empty() && labels.background.empty())
    throw InputError(path.string() + ": no labelled pixel (pure red = character, pure blue = background)");
  if (!frame_size.empty()) {
    const cv::Rect frame(cv::Point(0, 0), frame_size);
    for (const auto* list : {&labels.character, &labels.background})
      for (const cv::Point& p : *list)
        if (!frame.contains(p))
          throw InputError(path.string() + ": labelled point (" + std::to_string(p.x) + ", " +
                           std::to_string(p.y) + ") lies outside its frame");
  }
  return labels;
}

}  // namespace celkit::segment
