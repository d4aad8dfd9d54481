#include <celkit/core/error.h>
#include <celkit/core/image_io.h>

#include <fstream>
#include <iterator>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "support/test_support.h"

namespace celkit {
namespace {

// Writes `image` as `file` in a scratch folder and reads it back.
cv::Mat round_trip(const cv::Mat& image, const std::string& file) {
  const auto dir = test::scratch_dir(file);
  write_image(dir / file, image);
  return read_image(dir / file);
}

// read_image refuses the file with an InputError whose message holds `message`.
void expect_refused(const std::filesystem::path& path, const std::string& message) {
  try {
    read_image(path);
    ADD_FAILURE() << path << ": no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(ImageIo, RgbaPngKeepsStraightAlpha) {
  cv::Mat rgba(4, 5, CV_8UC4, cv::Scalar(200, 100, 50, 128));
  rgba.at<cv::Vec4b>(0, 0) = {10, 20, 30, 0};  // colour under zero alpha survives too
  const cv::Mat back = round_trip(rgba, "a.png");
  ASSERT_EQ(back.type(), CV_8UC4);
  EXPECT_EQ(cv::norm(back, rgba, cv::NORM_INF), 0.0);
}

TEST(ImageIo, SixteenBitIsKept) {
  cv::Mat rgb(3, 3, CV_16UC3);
  cv::randu(rgb, 0, 65535);
  const cv::Mat back = round_trip(rgb, "b.png");
  ASSERT_EQ(back.type(), CV_16UC3);
  EXPECT_EQ(cv::norm(back, rgb, cv::NORM_INF), 0.0);
}

TEST(ImageIo, FloatExrIsKept) {
  const cv::Mat rgba(3, 3, CV_32FC4, cv::Scalar(0.25f, 0.5f, 1.5f, 0.75f));
  const cv::Mat back = round_trip(rgba, "c.exr");
  ASSERT_EQ(back.depth(), CV_32F);
  ASSERT_EQ(back.channels(), 4);
  EXPECT_LT(cv::norm(back, rgba, cv::NORM_INF), 1e-3);  // EXR stores half floats by default
}

TEST(ImageIo, MissingAndCorruptFilesNameTheFile) {
  const auto dir = test::scratch_dir("bad");
  expect_refused(dir / "missing.png", "missing.png");
  std::ofstream(dir / "corrupt.png") << "not a png at all";
  EXPECT_THROW(read_image(dir / "corrupt.png"), InputError);
}

TEST(ImageIo, AHugeDeclaredSizeIsRefusedBeforeAnyPixelIsRead) {
  // A 24-byte file whose header declares 20,000 x 6,000 grey pixels (120 megapixels).
  const auto dir = test::scratch_dir("huge");
  std::ofstream(dir / "huge.pgm", std::ios::binary) << "P5\n20000 6000\n255\n" << std::string(5, '\0');
  expect_refused(dir / "huge.pgm", "huge.pgm: 20000x6000 pixels, over the limit");
  // Under the limit, the same header with too few pixels is a truncated file, refused too.
  std::ofstream(dir / "short.pgm", std::ios::binary) << "P5\n2000 600\n255\n" << std::string(5, '\0');
  EXPECT_THROW(read_image(dir / "short.pgm"), InputError);
  // Odd shapes read as they are: 1 x N and N x 1.
  for (const cv::Size size : {cv::Size(1, 7), cv::Size(7, 1)}) {
    write_image(dir / "thin.png", cv::Mat(size, CV_8U, cv::Scalar(9)));
    EXPECT_EQ(read_image(dir / "thin.png").size(), size);
  }
}

TEST(ImageIo, AnExrHeaderAttributeLargerThanTheFileIsRefusedAtOnce) {
  // Found by fuzzing: OpenEXR allocated and filled the 1.6 GB string this header declares (6 s,
  // 1.7 GB) before failing.
  const auto dir = test::scratch_dir("exr");
  std::string file("\x76\x2f\x31\x01\x02\x00\x00\x00", 8);
  file += std::string("comments\0string\0", 16) + std::string("\x04\x00\x00\x60", 4) + "short";
  std::ofstream(dir / "huge_attribute.exr", std::ios::binary) << file;
  expect_refused(dir / "huge_attribute.exr", "huge_attribute.exr: corrupt EXR header");
}

TEST(ImageIo, AnExrNameLongerThanOpenExrReadsIsSplitWhereOpenExrSplitsIt) {
  // Found by fuzzing: OpenEXR reads at most 32 characters of a name, so the rest of this 36-letter
  // one is the type, and the type "string" is read as the size, 1.77 GB, which it allocated.
  const auto dir = test::scratch_dir("exr_name");
  std::string file("\x76\x2f\x31\x01\x02\x00\x00\x00", 8);
  file += "abcdefghijklmnopqrstuvwxyz012345" + std::string("type\0string\0", 12) + std::string("\x05\x00\x00\x00", 4) +
          "hello" + std::string(1, '\0');
  std::ofstream(dir / "long_name.exr", std::ios::binary) << file;
  expect_refused(dir / "long_name.exr", "long_name.exr: corrupt EXR header (an attribute of 1769108595 bytes");
}

TEST(ImageIo, APngChunkLargerThanTheFileIsRefusedAtOnce) {
  // Found by fuzzing: libpng allocated the 1.7 GB that a tEXt chunk declared (10 s, 1.8 GB)
  // before failing. The chunk goes after a real PNG's IHDR (8 + 25 bytes).
  const auto dir = test::scratch_dir("png");
  write_image(dir / "real.png", cv::Mat(6, 9, CV_8UC3, cv::Scalar(10, 20, 30)));
  std::ifstream in(dir / "real.png", std::ios::binary);
  const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string chunk = std::string("\x66\x66\x66\x66tEXt", 8) + "key";
  std::ofstream(dir / "huge_chunk.png", std::ios::binary) << png.substr(0, 33) + chunk + png.substr(33);
  expect_refused(dir / "huge_chunk.png", "huge_chunk.png: corrupt PNG header (a chunk of 1717986918 bytes");
  EXPECT_EQ(read_image(dir / "real.png").size(), cv::Size(9, 6));  // its chunks all fit
}

TEST(ImageIo, NanOrInfinityInAFloatImageIsRefusedNamingThePixel) {
  const auto dir = test::scratch_dir("nan");
  cv::Mat image(6, 9, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5));
  image.at<cv::Vec3f>(4, 7)[1] = std::numeric_limits<float>::quiet_NaN();
  write_image(dir / "nan.exr", image);
  expect_refused(dir / "nan.exr", "nan.exr: pixel (7, 4) is not a finite number");
  image.at<cv::Vec3f>(4, 7)[1] = -std::numeric_limits<float>::infinity();
  write_image(dir / "inf.tif", image);
  EXPECT_THROW(read_image(dir / "inf.tif"), InputError);
}

}  // namespace
}  // namespace celkit
