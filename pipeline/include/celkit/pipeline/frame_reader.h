#pragma once
// The library build's reader (build_library.h): frames decoded in sequence order, each once. A
// model that wants optical flow needs each frame's neighbours too; a frame decoded as the next
// one's neighbour is kept for its own turn and for the frame after it, so the three reads a
// frame once took (as itself and as either neighbour) are one.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace celkit::pipeline {

struct DecodedFrame {
  std::shared_ptr<const cv::Mat> frame;           // null if it could not be read
  std::shared_ptr<const cv::Mat> previous, next;  // with neighbours: readable and of the frame's size
  std::string error;                              // why the frame could not be read
};

class FrameReader {
 public:
  // `frames` must outlive the reader. With `neighbours`, read() also gives each frame's
  // neighbours in `frames`.
  FrameReader(const std::vector<std::filesystem::path>& frames, bool neighbours);

  // Frame i; calls must come in increasing i, as a build's frames do.
  DecodedFrame read(std::size_t i);

 private:
  struct Entry {
    std::shared_ptr<const cv::Mat> image;  // null: unreadable, and why
    std::string error;
  };
  const Entry& decoded(std::size_t i);

  const std::vector<std::filesystem::path>& frames_;
  const bool neighbours_;
  std::map<std::size_t, Entry> cache_;  // frames i-1 to i+1 at most
};

}  // namespace celkit::pipeline
