#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/segment/labels.h>

#include <fstream>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace celkit::segment {
namespace {

TEST(Labels, ScribbleGivesRedAsCharacterAndBlueAsBackground) {
  const auto dir = test::scratch_dir("scribble");
  cv::Mat scribble(10, 12, CV_8UC3, cv::Scalar(0, 0, 0));
  scribble.at<cv::Vec3b>(2, 3) = {255, 0, 0};
  scribble.at<cv::Vec3b>(4, 5) = {255, 0, 0};
  scribble.at<cv::Vec3b>(7, 8) = {0, 0, 255};
  scribble.at<cv::Vec3b>(1, 1) = {250, 0, 0};  // not pure: unlabelled
  write_image(dir / "s.png", scribble);
  const FrameLabels labels = read_labels(dir / "s.png", {12, 10});
  ASSERT_EQ(labels.character.size(), 2u);
  EXPECT_EQ(labels.character[0], cv::Point(3, 2));
  ASSERT_EQ(labels.background.size(), 1u);
  EXPECT_EQ(labels.background[0], cv::Point(8, 7));
}

TEST(Labels, JsonPointsNameTheirFrame) {
  const auto dir = test::scratch_dir("json");
  std::ofstream(dir / "l.json") << R"({"frame": "f.png", "character": [[1, 2], [3.4, 4]], "background": [[5, 6]]})";
  const FrameLabels labels = read_labels(dir / "l.json", {10, 10});
  EXPECT_EQ(labels.frame, dir / "f.png");
  ASSERT_EQ(labels.character.size(), 2u);
  EXPECT_EQ(labels.character[1], cv::Point(3, 4));
  EXPECT_EQ(labels.background.size(), 1u);
}

TEST(Labels, BadLabelsAreInputErrors) {
  const auto dir = test::scratch_dir("bad");
  write_image(dir / "empty.png", cv::Mat(10, 10, CV_8UC3, cv::Scalar(0, 0, 0)));
  EXPECT_THROW(read_labels(dir / "empty.png", {10, 10}), InputError);  // nothing labelled
  cv::Mat s(10, 10, CV_8UC3, cv::Scalar(0, 0, 0));
  s.at<cv::Vec3b>(0, 0) = {255, 0, 0};
  write_image(dir / "s.png", s);
  EXPECT_THROW(read_labels(dir / "s.png", {20, 10}), InputError);  // another size
  std::ofstream(dir / "out.json") << R"({"character": [[50, 2]]})";
  EXPECT_THROW(read_labels(dir / "out.json", {10, 10}), InputError);  // outside the frame
  std::ofstream(dir / "broken.json") << R"({"character": [[1, 2]})";
  EXPECT_THROW(read_labels(dir / "broken.json", {10, 10}), InputError);  // not JSON
}

TEST(Labels, AScribbleOfAnotherSizeIsRefusedFromItsHeaderBeforeItsPixelsAreDecoded) {
  // Found by fuzzing: a few bytes declaring a 9,000 x 9,000 16-bit RGB image were decoded
  // (486 MB, more as float) before their size was compared with the frame's.
  const auto dir = test::scratch_dir("huge");
  std::ofstream(dir / "huge.ppm", std::ios::binary) << "P6\n9000 9000\n65535\n" << std::string(5, '\0');
  try {
    read_labels(dir / "huge.ppm", {12, 10});
    FAIL() << "no error";
  } catch (const InputError& e) {  // the size, not "cannot decode": the pixels were never read
    EXPECT_NE(std::string(e.what()).find("huge.ppm: scribble is 9000x9000 but its frame is 12x10"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace celkit::segment
