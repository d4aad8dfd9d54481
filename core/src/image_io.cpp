#include <celkit/core/image_io.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <algorithm>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <opencv2/core.hpp>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>

#include "image_headers.h"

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

}  // namespace

namespace {

// Where OpenImageIO encodes an image: memory, when the format allows it, so that the bytes are
// then written with every step checked (its own file writers do not report a write that a full
// disk cuts short).
class EncodedImage {
 public:
  // Points `spec` at the memory buffer if `output` can write there.
  void attach(const OIIO::ImageOutput& output, OIIO::ImageSpec& spec) {
    in_memory_ = output.supports("ioproxy");
    if (in_memory_) spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &pointer_);
  }
  // Writes the encoded bytes to `tmp` (a no-op if OpenImageIO wrote the file itself).
  void write(const std::filesystem::path& path, const std::filesystem::path& tmp) const {
    if (!in_memory_) return;
    std::FILE* file = std::fopen(tmp.c_str(), "wb");
    if (!file) throw InputError(path.string() + ": cannot write: " + std::strerror(errno));
    const bool wrote = std::fwrite(bytes_.data(), 1, bytes_.size(), file) == bytes_.size();
    const int write_error = errno;
    const bool closed = std::fclose(file) == 0;
    if (!wrote || !closed) throw InputError(path.string() + ": cannot write: " + std::strerror(wrote ? errno : write_error));
  }

 private:
  std::vector<unsigned char> bytes_;
  OIIO::Filesystem::IOVecOutput proxy_{bytes_};
  OIIO::Filesystem::IOProxy* pointer_ = &proxy_;
  bool in_memory_ = false;
};

}  // namespace

void write_animation(const std::filesystem::path& path, const std::vector<cv::Mat>& frames, int fps) {
  if (frames.empty() || frames[0].empty() || type_for(frames[0].depth()) == OIIO::TypeDesc::UNKNOWN)
    throw InputError(path.string() + ": no frames to animate");
  for (const cv::Mat& f : frames)
    if (f.size() != frames[0].size() || f.type() != frames[0].type())
      throw InputError(path.string() + ": the animation's frames differ in size or type");
  const OIIO::TypeDesc type = type_for(frames[0].depth());
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    auto output = OIIO::ImageOutput::create(path.string());
    if (!output || !output->supports("multiimage"))
      throw InputError(path.string() + ": this format cannot hold an animation");
    OIIO::ImageSpec spec(frames[0].cols, frames[0].rows, frames[0].channels(), type);
    const int rate[2] = {fps, 1};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
    spec.attribute("oiio:LoopCount", 0);
    EncodedImage encoded;
    encoded.attach(*output, spec);
    const std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
    bool ok = output->open(tmp.string(), static_cast<int>(specs.size()), specs.data());
    for (std::size_t i = 0; ok && i < frames.size(); ++i) {
      const cv::Mat pixels = frames[i].isContinuous() ? frames[i] : frames[i].clone();
      if (i > 0) ok = output->open(tmp.string(), spec, OIIO::ImageOutput::AppendSubimage);
      ok = ok && output->write_image(type, pixels.data);
    }
    if (!ok || !output->close()) {
      const std::string message = output->geterror();
      throw InputError(path.string() + ": cannot write animation: " + message.substr(0, message.find('\n')));
    }
    encoded.write(path, tmp);
  });
}

double full_scale(int depth) {
  switch (depth) {
    case CV_8U: return 255.0;
    case CV_16U: return 65535.0;
    default: return 1.0;
  }
}

cv::Mat read_image(const std::filesystem::path& path) { return read_image(path, [](const ImageHeader&) {}); }

cv::Mat read_image(const std::filesystem::path& path, const std::function<void(const ImageHeader&)>& accept) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path.string() + ": no such file");
  check_declared_sizes(path);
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
  accept({cv::Size(spec.width, spec.height), channels, depth});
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
    if (std::string_view(output->format_name()) == "png") {
      // zlib's run-length strategy over the "up" filter: measured on a 576x1008 RGBA cutout,
      // 12 ms against 43 ms for libpng's default (every filter tried per row, deflate level 6),
      // for a file 5 % larger; masks 1.7 ms against 5.3 ms, and smaller. Lossless either way.
      spec.attribute("compression", "rle");
      spec.attribute("png:filter", 0x20);  // PNG_FILTER_UP
    }
    EncodedImage encoded;
    encoded.attach(*output, spec);
    if (!output->open(tmp.string(), spec) || !output->write_image(type, pixels.data) || !output->close()) {
      const std::string message = output->geterror();
      throw InputError(path.string() + ": cannot write image: " + message.substr(0, message.find('\n')));
    }
    encoded.write(path, tmp);
  });
}

}  // namespace celkit
