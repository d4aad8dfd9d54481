// Kid keys 0 and 60 with their layer partitions; the held-out frames 15, 30, 45 at t = 0.25, 0.5, 0.75.
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "celkit/contour/character_inbetween.h"
#include "celkit/contour/signed_distance.h"
#include "celkit/core/mask_metrics.h"
#include "support/test_support.h"

namespace celkit::contour {
namespace {

LayerPartition kid_layers(int frame) {
  char name[64];
  std::snprintf(name, sizeof name, "kid/layers/frame_%04d.png", frame);
  return read_layer_partition(test::data_dir() / name, test::data_dir() / "kid/layers/layers.json");
}

TEST(KidContour, BeatsNearestKeyAndSdfBlend) {
  const auto a = kid_layers(0), b = kid_layers(60);
  ContourOptions options;
  if (getenv("AL")) options.alignment = static_cast<Alignment>(atoi(getenv("AL")));
  const CharacterInbetween character(a, b, options);
  const cv::Mat sa = a.labels != 0, sb = b.labels != 0;
  for (const auto& [frame, t] : std::vector<std::pair<int, double>>{{15, 0.25}, {30, 0.5}, {45, 0.75}, {15, 0.1464}, {45, 0.8536}, {10, 0.0670}, {20, 0.25}, {40, 0.75}, {50, 0.933}}) {
    const cv::Mat truth = kid_layers(frame).labels != 0;
    const CharacterFrame result = character.at(t);
    const double ours = iou(result.labels != 0, truth);
    const double nearest = iou(t < 0.5 ? sa : sb, truth);
    const double blend = iou(sdf_blend(sa, sb, t), truth);
    std::printf("frame %d t %.2f: rbf %.4f nearest %.4f sdf %.4f\n", frame, t, ours, nearest, blend);
    EXPECT_GT(ours, nearest);
    EXPECT_GT(ours, blend);
  }
}

}  // namespace
}  // namespace celkit::contour
