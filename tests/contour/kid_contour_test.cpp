// The kid keys 0 and 60 with their layer partitions (data/kid/layers); the held-out frames
// 15, 30, 45 at t = 0.25, 0.5, 0.75. Silhouette IoU against the true frame, for celkit and for
// the shape inbetweens a user already has: the nearest key and a linear blend of signed
// distance fields of the whole silhouettes.
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <celkit/contour/character_inbetween.h>
#include <celkit/contour/signed_distance.h>
#include <celkit/core/mask_metrics.h>
#include "support/test_support.h"

namespace celkit::contour {
namespace {

LayerPartition kid_layers(int frame) {
  char name[64];
  std::snprintf(name, sizeof name, "kid/layers/frame_%04d.png", frame);
  return read_layer_partition(test::data_dir() / name, test::data_dir() / "kid/layers/layers.json");
}

TEST(KidContour, IdenticalKeysGiveEveryLayerBack) {
  const auto key = kid_layers(0);
  const CharacterInbetween character(key, key);
  const CharacterFrame frame = character.at(0.5);
  for (const auto& [id, slice] : frame.layers) EXPECT_GE(iou(slice.mask, layer_mask(key, id)), 0.9999) << "layer " << id;
  EXPECT_GE(iou(frame.labels != 0, key.labels != 0), 0.9999);
}

struct HeldOut {
  int frame;
  double t;
  double reached;       // celkit's IoU measured when this test was written, less 0.0005
  bool beats_nearest;   // the kid eases into key 60: frame 45 is already close to it
};

TEST(KidContour, ReassembledInbetweenAgainstHeldOutFrames) {
  const auto a = kid_layers(0), b = kid_layers(60);
  const CharacterInbetween character(a, b);
  const cv::Mat sa = a.labels != 0, sb = b.labels != 0;
  // Measured: 0.9967 / 0.9932 / 0.9929; nearest key 0.9860 / 0.9829 / 0.9951; SDF blend 0.9951 / 0.9919 / 0.9925.
  for (const HeldOut& h : {HeldOut{15, 0.25, 0.9962, true}, HeldOut{30, 0.5, 0.9927, true}, HeldOut{45, 0.75, 0.9924, false}}) {
    const cv::Mat truth = kid_layers(h.frame).labels != 0;
    const double ours = iou(character.at(h.t).labels != 0, truth);
    const double nearest = iou(h.t < 0.5 ? sa : sb, truth);
    const double blend = iou(sdf_blend(sa, sb, h.t), truth);
    std::printf("frame %d, t = %.2f: celkit %.4f, nearest key %.4f, SDF blend %.4f\n", h.frame, h.t, ours, nearest, blend);
    EXPECT_GE(ours, h.reached);
    EXPECT_GT(ours, blend) << "frame " << h.frame;
    if (h.beats_nearest) EXPECT_GT(ours, nearest) << "frame " << h.frame;
  }
}

}  // namespace
}  // namespace celkit::contour
