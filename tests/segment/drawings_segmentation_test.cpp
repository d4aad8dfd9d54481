// Photographed drawings (data/drawings): the SVM finds the ink; the filled silhouette of the
// ground truth comes from hole filling (de Juan & Bodenheimer Sec. 3), which only closed outlines
// reach, or from the line-art method's cut, which closes gaps. Labels are the JSON points of
// data/drawings/charN/labels.json (scripts/make_drawing_labels.py).
#include <celkit/core/image_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/segment/morphology.h>
#include <celkit/segment/segmenter.h>
#include <celkit/segment/train_model.h>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace celkit::segment {
namespace {

struct DrawingScore {
  double filled = 0, unfilled = 0;  // IoU with and without hole filling
};

DrawingScore segment_drawing(const std::string& name) {
  const auto dir = test::data_dir() / "drawings" / name;
  const Segmenter segmenter(train_model({{{}, dir / "labels.json"}}));  // the JSON names its frame
  const cv::Mat raw = segmenter.classify(read_image(dir / "image.png"));
  const cv::Mat truth = mask_from_image(read_image(dir / "mask.png"));
  MorphologyOptions options;
  return {iou(clean_mask(raw, options), truth), iou(keep_regions(raw, options), truth)};
}

TEST(DrawingsSegmentation, ClosedOutlinesFillToTheSilhouette) {
  const DrawingScore s = segment_drawing("char1");  // marker, closed outline
  EXPECT_GE(s.filled, 0.94);                        // measured 0.954
  EXPECT_LT(s.unfilled, 0.5);                       // the ink alone is far from the silhouette
}

TEST(DrawingsSegmentation, EveryDrawingGainsFromHoleFilling) {
  // Measured (filled): char1 0.954, char2 0.640 (open stick limbs), char3 0.875, char4 0.766.
  const std::pair<const char*, double> expected[] = {{"char1", 0.94}, {"char2", 0.60}, {"char3", 0.85}, {"char4", 0.74}};
  for (const auto& [name, floor] : expected) {
    const DrawingScore s = segment_drawing(name);
    EXPECT_GE(s.filled, floor) << name;
    EXPECT_GT(s.filled, s.unfilled + 0.1) << name;
  }
}

struct MethodScore {
  Method ran;  // Auto resolved
  double iou = 0;
};

MethodScore segment_drawing(const std::string& name, Method method) {
  const auto dir = test::data_dir() / "drawings" / name;
  const Segmenter segmenter(train_model({{{}, dir / "labels.json"}}), Classification::Tabulated, method);
  const cv::Mat mask = segmenter.segment(read_image(dir / "image.png"), {}, {});
  return {segmenter.method(), iou(mask, mask_from_image(read_image(dir / "mask.png")))};
}

TEST(DrawingsSegmentation, LineArtClosesOpenOutlinesOnEveryDrawing) {
  // Measured (line-art against exposure): char1 0.991 / 0.954, char2 0.968 / 0.640,
  // char3 0.965 / 0.875, char4 0.965 / 0.766 (issue 12's target: 0.93).
  for (const char* name : {"char1", "char2", "char3", "char4"}) {
    const double line_art = segment_drawing(name, Method::LineArt).iou;
    EXPECT_GE(line_art, 0.955) << name;
    EXPECT_GT(line_art, segment_drawing(name, Method::Exposure).iou + 0.02) << name;
  }
}

TEST(DrawingsSegmentation, AutoTakesEveryDrawingForLineArt) {
  // The ink covers 38-68 % of the silhouette it encloses (a cel's paint: 98-100 %).
  for (const char* name : {"char1", "char2", "char3", "char4"}) {
    const MethodScore automatic = segment_drawing(name, Method::Auto);
    EXPECT_EQ(automatic.ran, Method::LineArt) << name;
    EXPECT_EQ(automatic.iou, segment_drawing(name, Method::LineArt).iou) << name;
  }
}

}  // namespace
}  // namespace celkit::segment
