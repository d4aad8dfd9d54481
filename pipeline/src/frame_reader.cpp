#include <celkit/pipeline/frame_reader.h>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>

namespace celkit::pipeline {

FrameReader::FrameReader(const std::vector<std::filesystem::path>& frames, bool neighbours)
    : frames_(frames), neighbours_(neighbours) {}

const FrameReader::Entry& FrameReader::decoded(std::size_t i) {
  if (const auto it = cache_.find(i); it != cache_.end()) return it->second;
  Entry entry;
  try {
    entry.image = std::make_shared<const cv::Mat>(read_image(frames_[i]));
  } catch (const InputError& e) {
    entry.error = e.what();
  }
  return cache_[i] = std::move(entry);
}

DecodedFrame FrameReader::read(std::size_t i) {
  if (!neighbours_) cache_.clear();  // nothing is kept without neighbours
  std::erase_if(cache_, [&](const auto& entry) { return entry.first + 1 < i; });
  DecodedFrame d;
  const Entry& self = decoded(i);
  d.frame = self.image;
  d.error = self.error;
  if (!d.frame || !neighbours_) return d;
  const auto neighbour = [&](std::size_t j) -> std::shared_ptr<const cv::Mat> {
    const Entry& e = decoded(j);
    return e.image && e.image->size() == d.frame->size() ? e.image : nullptr;
  };
  if (i > 0) d.previous = neighbour(i - 1);
  if (i + 1 < frames_.size()) d.next = neighbour(i + 1);
  return d;
}

}  // namespace celkit::pipeline
