#include <celkit/contour/layer_partition.h>

#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <celkit/contour/character_inbetween.h>
#include <celkit/contour/layer_edits.h>
#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include "contour/shapes.h"
#include "support/test_support.h"

namespace celkit::contour {
namespace {

// One scratch folder per test (scratch_dir empties the folder it returns).
const std::filesystem::path& scratch() {
  static std::map<std::string, std::filesystem::path> dirs;
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  if (!dirs.count(test)) dirs[test] = test::scratch_dir("layer_partition");
  return dirs[test];
}

std::filesystem::path write_labels(const std::string& name, const cv::Mat& labels) {
  const auto path = scratch() / name;
  write_image(path, labels);
  return path;
}

std::filesystem::path write_text(const std::string& name, const std::string& text) {
  const auto path = scratch() / name;
  std::ofstream(path) << text;
  return path;
}

cv::Mat two_layers(cv::Point offset = {0, 0}) {
  cv::Mat labels(100, 120, CV_8U, cv::Scalar(0));
  labels.setTo(2, shapes::disc(labels.size(), cv::Point2d(40, 50) + cv::Point2d(offset), 25));
  labels.setTo(1, shapes::disc(labels.size(), cv::Point2d(75, 45) + cv::Point2d(offset), 18));
  return labels;
}

TEST(LayerPartition, NamesAndPaintOrder) {
  const auto png = write_labels("a.png", two_layers());
  const auto p = read_layer_partition(png, write_text("a.json", R"({"0": "none", "1": "head", "2": "body"})"));
  ASSERT_EQ(p.layers.size(), 2u);
  EXPECT_EQ(p.layers[0].id, 2);  // default: lower ids in front, so 2 is painted first
  EXPECT_EQ(p.layers[1].name, "head");
  EXPECT_EQ(p.depth, CV_8U);
  const auto ordered = read_layer_partition(png, write_text("b.json", R"({"1": "head", "2": "body", "paint_order": [1, 2]})"));
  EXPECT_EQ(ordered.layers[0].id, 1);
  const auto unnamed = read_layer_partition(png);
  EXPECT_EQ(unnamed.layers[1].name, "layer 1");
  EXPECT_EQ(cv::countNonZero(layer_mask(p, 1)), cv::countNonZero(two_layers() == 1));
}

TEST(LayerPartition, BadFilesNameTheFault) {
  const auto png = write_labels("c.png", two_layers());
  EXPECT_THROW(read_layer_partition(write_labels("rgb.png", cv::Mat(10, 10, CV_8UC3, cv::Scalar(1, 2, 3)))), InputError);
  EXPECT_THROW(read_layer_partition(png, write_text("d.json", R"({"1": "head"})")), InputError);  // layer 2 unnamed
  EXPECT_THROW(read_layer_partition(png, write_text("e.json", R"({"1": "a", "2": "b", "paint_order": [1]})")), InputError);
  EXPECT_THROW(read_layer_partition(png, write_text("f.json", "[1, 2]")), InputError);
  EXPECT_THROW(read_layer_partition(scratch() / "missing.png"), InputError);
  // A colour file is refused from its header: this one declares 9,000 x 9,000 16-bit RGB in a
  // few bytes, and the message says what it is, not that its pixels could not be decoded.
  std::ofstream(scratch() / "huge.ppm", std::ios::binary) << "P6\n9000 9000\n65535\n" << std::string(5, '\0');
  try {
    read_layer_partition(scratch() / "huge.ppm");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("huge.ppm: not a layer label image"), std::string::npos) << e.what();
  }
}

TEST(CharacterInbetween, ComposesLayersInPaintOrderAndRefusesOneSidedLayers) {
  const auto a = read_layer_partition(write_labels("k0.png", two_layers()));
  const auto b = read_layer_partition(write_labels("k1.png", two_layers({6, 3})));
  const CharacterInbetween character(a, b);
  const CharacterFrame frame = character.at(0.5);
  EXPECT_EQ(frame.labels.type(), CV_8U);
  EXPECT_EQ(frame.layers.size(), 2u);
  // The head (1) overlaps the body (2) and is painted last, so it wins the overlap.
  EXPECT_GT(cv::countNonZero(frame.labels == 1), 0.98 * cv::countNonZero(two_layers() == 1));

  cv::Mat only_body = two_layers();
  only_body.setTo(0, only_body == 1);
  const auto c = read_layer_partition(write_labels("k2.png", only_body));
  EXPECT_THROW(CharacterInbetween(a, c), InputError);
  EXPECT_THROW(CharacterInbetween(c, a), InputError);
  const auto small = read_layer_partition(write_labels("k3.png", cv::Mat(50, 50, CV_8U, cv::Scalar(1))));
  EXPECT_THROW(CharacterInbetween(a, small), InputError);
}

TEST(LayerEdits, PairsAndConstraintsPerLayer) {
  const auto edits = read_layer_edits(write_text("edits.json", R"({"tween": {}, "layers": {"2": {
      "icp_pairs": [[[1, 2], [3, 4]], [[5, 6], [7, 8.5]]],
      "constraints": [{"t": 0.25, "point": [10, 20]}]}}})"));
  ASSERT_EQ(edits.size(), 1u);
  const LayerEdits& e = edits.at(2);
  ASSERT_EQ(e.pairs_a.size(), 2u);
  EXPECT_EQ(e.pairs_b[1], cv::Point2d(7, 8.5));
  ASSERT_EQ(e.constraints.size(), 1u);
  EXPECT_EQ(e.constraints[0].t, 0.25);
  EXPECT_EQ(e.constraints[0].position, cv::Point2d(10, 20));
  for (const char* bad : {R"({"layers": {"x": {}}})", R"({"layers": {"1": {"icp_pairs": [[[1, 2], [3, 4]]]}}})",
                          R"({"layers": {"1": {"constraints": [{"t": 1.0, "point": [1, 2]}]}}})",
                          R"({"layers": {"1": {"constraints": [{"t": 0.5, "point": [1]}]}}})"}) {
    EXPECT_THROW(read_layer_edits(write_text("bad.json", bad)), InputError) << bad;
  }
}

}  // namespace
}  // namespace celkit::contour
