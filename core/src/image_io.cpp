#include <celkit/core/image_io.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <opencv2/core.hpp>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>

namespace celkit {
namespace {

// The celkit depth and the OIIO sample type of a file's native format.
std::pair<int, OIIO::TypeDesc> depth_for(const OIIO::TypeDesc& format) {
  if (format == OIIO::TypeDesc::UINT8 || format == OIIO::TypeDesc::INT8)
    return {CV_8U, OIIO::TypeDesc::UINT8};
  if (format == OIIO::TypeDesc::UINT16 || format == OIIO::TypeDesc::INT16)
    return {CV_16U, OIIO::TypeDesc::UINT16};
  return {CV_32F, OIIO::TypeDesc::FLOAT};
}

OIIO::TypeDesc type_for(int depth) {
  switch (depth) {
    case CV_8U: return OIIO::TypeDesc::UINT8;
    case CV_16U: return OIIO::TypeDesc::UINT16;
    case CV_32F: return OIIO::TypeDesc::FLOAT;
    default: return OIIO::TypeDesc::UNKNOWN;
  }
}

std::string oiio_message(const std::string& fallback) {
  std::string message = OIIO::geterror();
  message.erase(std::remove(message.begin(), message.end(), '\n'), message.end());
  return message.empty() ? fallback : message;
}

// OpenEXR reads each header attribute at the size the file declares for it, allocating and
// filling that much first: a 700-byte file declaring a 1.7 GB string took 6 s and 1.7 GB before
// failing (found by fuzzing). An attribute cannot be larger than the file, so the headers are
// walked first (up to their first megabyte) and such a file refused.
void check_exr_headers(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(1 << 20, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::uintmax_t file_size = std::filesystem::file_size(path);
  if (head.size() < 8 || head.compare(0, 4, "\x76\x2f\x31\x01") != 0) return;  // not EXR: OIIO says why
  std::size_t at = 8;
  const auto name = [&] {  // a null-terminated string; false at the buffer's end
    const std::size_t end = head.find('\0', at);
    if (end == std::string::npos) return std::string::npos;
    const std::size_t length = end - at;
    at = end + 1;
    return length;
  };
  while (at < head.size()) {
    const std::size_t attribute = name();
    if (attribute == std::string::npos) return;
    if (attribute == 0) {  // the end of a header; an empty one ends a multi-part file's list
      if (at < head.size() && head[at] == '\0') return;
      continue;
    }
    if (name() == std::string::npos || at + 4 > head.size()) return;
    std::int32_t size = 0;
    std::memcpy(&size, head.data() + at, 4);  // little-endian, as x86 and ARM store it
    at += 4;
    if (size < 0 || static_cast<std::uintmax_t>(size) > file_size - std::min<std::uintmax_t>(file_size, at)) {
      throw InputError(path.string() + ": corrupt EXR header (an attribute of " + std::to_string(size) +
                       " bytes in a file of " + std::to_string(file_size) + ")");
    }
    at += static_cast<std::size_t>(size);
  }
}

}  // namespace

double full_scale(int depth) {
  switch (depth) {
    case CV_8U: return 255.0;
    case CV_16U: return 65535.0;
    default: return 1.0;
  }
}

cv::Mat read_image(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path.string() + ": no such file");
  check_exr_headers(path);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(path.string(), &config);
  if (!input) throw InputError(path.string() + ": cannot read image: " + oiio_message("unknown format"));
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw InputError(path.string() + ": image has no pixels");
  if (static_cast<double>(spec.width) * spec.height > kMaxImagePixels) {
    throw InputError(path.string() + ": " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                     " pixels, over the limit of 100 megapixels");
  }
  const int channels = std::min(spec.nchannels, 4);
  const auto [depth, type] = depth_for(spec.format);
  cv::Mat image(spec.height, spec.width, CV_MAKETYPE(depth, channels));
  if (!input->read_image(0, 0, 0, channels, type, image.data)) {
    const std::string message = input->geterror();
    throw InputError(path.string() + ": cannot decode image: " +
                     (message.empty() ? "truncated or corrupt" : message.substr(0, message.find('\n'))));
  }
  input->close();
  // No stage has a meaning for NaN or infinity, and each would carry it into its outputs.
  cv::Point bad;
  if (depth == CV_32F && !cv::checkRange(image.reshape(1), true, &bad)) {
    throw InputError(path.string() + ": pixel (" + std::to_string(bad.x / channels) + ", " + std::to_string(bad.y) +
                     ") is not a finite number (NaN or infinity)");
  }
  return image;
}

void write_image(const std::filesystem::path& path, const cv::Mat& image) {
  const OIIO::TypeDesc type = type_for(image.depth());
  if (image.empty() || type == OIIO::TypeDesc::UNKNOWN || image.channels() > 4)
    throw InputError(path.string() + ": cannot write an image of this type");
  const cv::Mat pixels = image.isContinuous() ? image : image.clone();
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto output = OIIO::ImageOutput::create(tmp.string());
    if (!output) throw InputError(path.string() + ": no image format for this extension");
    OIIO::ImageSpec spec(pixels.cols, pixels.rows, pixels.channels(), type);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!output->open(tmp.string(), spec) || !output->write_image(type, pixels.data) || !output->close()) {
      const std::string message = output->geterror();
      throw InputError(path.string() + ": cannot write image: " + message.substr(0, message.find('\n')));
    }
  });
}

}  // namespace celkit
