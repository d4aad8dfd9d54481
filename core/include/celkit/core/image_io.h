#pragma once
// Image files in and out through OpenImageIO: every format it reads (PNG, TIFF, JPEG, EXR, DPX...).
//
// Conventions, everywhere in celkit:
//  - an image is a cv::Mat whose channels are in file order: grey, grey+alpha, RGB or RGBA
//    (not OpenCV's BGR);
//  - the sample depth is kept: 8-bit files give CV_8U, 16-bit files CV_16U, anything else
//    (half, float, 32-bit) CV_32F with 1.0 = white;
//  - alpha is straight (unassociated) on read and on write, whatever the file format's habit.
#include <filesystem>
#include <functional>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace celkit {

// An image may declare at most this many pixels (a 10,000 x 10,000 scan); a file that declares
// more is refused before any pixel is allocated.
inline constexpr double kMaxImagePixels = 100e6;

// Reads the first subimage. More than four channels: the first four are kept.
// Throws InputError naming the file if it is missing, cannot be decoded, declares more than
// kMaxImagePixels, or (a float image) holds a NaN or an infinity.
cv::Mat read_image(const std::filesystem::path& path);

// What a file declares, before its pixels are decoded: its size, its channel count (at most
// four are kept) and the celkit depth it will be read at.
struct ImageHeader {
  cv::Size size;
  int channels = 0;
  int depth = 0;
};

// As above, with `accept` shown the header first: a caller that knows what it needs (the
// frame's size, one channel) throws from it, and the file is refused before any pixel is
// allocated. A 64x48 scribble is not read as the 100-megapixel float image its file declares.
cv::Mat read_image(const std::filesystem::path& path, const std::function<void(const ImageHeader&)>& accept);

// Writes an image atomically (temporary name, then rename); the format follows the extension.
// Accepts CV_8U, CV_16U and CV_32F with 1 to 4 channels; 4 channels are written as RGBA with
// straight alpha. Throws InputError if the extension is unknown or the write fails.
void write_image(const std::filesystem::path& path, const cv::Mat& image);

// Writes frames of one size and type as one animated image (an animated GIF: the format must
// hold several subimages), at `fps` frames per second, looping; atomically. Throws InputError
// if the frames are empty or differ, or the format cannot hold an animation.
void write_animation(const std::filesystem::path& path, const std::vector<cv::Mat>& frames, int fps);

// The value of full intensity for a celkit image depth: 255, 65535 or 1.0.
double full_scale(int depth);

}  // namespace celkit
