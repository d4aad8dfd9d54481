// Skeletal interpolation on real line art against the drawing it must reproduce, with spirals and
// linear trajectories in the same run (AnimeInbet's Chamfer distance x 1e5). Figures in the
// comments are those measured when the test was written.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/pipeline/evaluate_tween.h>
#include <celkit/pipeline/skeleton_proposal.h>
#include <celkit/pipeline/tween_keys.h>
#include <celkit/tween/segmented_tween.h>
#include <celkit/tween/skeleton.h>
#include "support/test_support.h"

namespace celkit::pipeline {
namespace {
namespace fs = std::filesystem;

// The kid's near arm (its layer, 2 in kid/layers) turned about the shoulder, the rest unchanged.
const cv::Point2d kShoulder(330, 345), kHand(335, 680);

cv::Point2d turned(cv::Point2d p, double degrees) {
  return cv::Point2d(cv::Matx23d(cv::getRotationMatrix2D(kShoulder, degrees, 1)) * cv::Vec3d(p.x, p.y, 1));
}

nlohmann::json kid_skeleton(double arm_degrees) {
  const cv::Point2d hand = turned(kHand, arm_degrees);
  return {{"joints", {{{"id", "shoulder"}, {"x", kShoulder.x}, {"y", kShoulder.y}}, {{"id", "hand"}, {"x", hand.x}, {"y", hand.y}},
                      {{"id", "neck"}, {"x", 290}, {"y", 300}}, {{"id", "hip"}, {"x", 300}, {"y", 640}},
                      {{"id", "crown"}, {"x", 250}, {"y", 120}}}},
          {"bones", {{{"id", "arm"}, {"joints", {"shoulder", "hand"}}}, {{"id", "body"}, {"joints", {"neck", "hip"}}},
                     {{"id", "head"}, {"joints", {"neck", "crown"}}}}}};
}

struct ArmKeys {
  fs::path a, b, skeleton_a, skeleton_b, edits;
};

// Keys with the arm at -degrees and +degrees, vectorized; key A's skeleton; the edits attaching
// key A's strokes on the arm (by its layer) to the arm, the others to body and head.
ArmKeys turned_arm_keys(double degrees) {
  const fs::path dir = test::scratch_dir("arm_" + std::to_string(static_cast<int>(degrees)));
  const cv::Mat art = line_art_grey(read_image(test::data_dir() / "kid/lineart/frame_0000.png"));
  const cv::Mat layers = read_image(test::data_dir() / "kid/layers/frame_0000.png");
  cv::Mat arm = layers == 2, rest = art.clone();
  rest.setTo(1.0f, arm);
  ArmKeys k{dir / "a.json", dir / "b.json", dir / "skeleton_a.json", dir / "skeleton_b.json", dir / "edits.json"};
  nlohmann::json attach = nlohmann::json::object();
  for (int side = 0; side < 2; ++side) {
    const double angle = side ? degrees : -degrees;
    const cv::Mat m = cv::getRotationMatrix2D(kShoulder, angle, 1);
    cv::Mat arm_art, arm_mask, key = rest.clone();
    cv::warpAffine(art, arm_art, m, art.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 1.0);
    cv::warpAffine(arm, arm_mask, m, art.size(), cv::INTER_NEAREST);
    arm_art.copyTo(key, arm_mask);
    const fs::path scan = dir / (side ? "b.png" : "a.png");
    key.convertTo(key, CV_8U, 255);
    write_image(scan, key);
    const StrokeGraph g = read_tween_key(scan);
    write_stroke_graph(side ? k.b : k.a, g);
    write_json(side ? k.skeleton_b : k.skeleton_a, kid_skeleton(angle));
    if (side) continue;
    cv::dilate(arm_mask, arm_mask, cv::Mat(), {-1, -1}, 2);
    for (const Stroke& s : g.strokes) {
      std::size_t on_arm = 0;
      for (const auto& v : s.points) {
        const cv::Point p(std::clamp(cvRound(v.position.x), 0, arm_mask.cols - 1), std::clamp(cvRound(v.position.y), 0, arm_mask.rows - 1));
        on_arm += arm_mask.at<uchar>(p) > 0;
      }
      attach[std::to_string(s.id)] = 2 * on_arm > s.points.size() ? nlohmann::json("arm") : nlohmann::json({"body", "head"});
    }
  }
  write_json(k.edits, {{"attach", attach}});
  return k;
}

TEST(SkeletalTween, ATurnedArmComesBackToTheDrawing) {
  // At t = 1/2 the arm is back where the artist drew it. Measured (skeletal, spirals, linear):
  // 10 degrees 1.55, 4.74, 4.32; 20 degrees 2.58, 11.32, 10.36; 40 degrees 2.22, 32.80, 31.09. The
  // vectorization alone is 0.40 from this scan (issue 13), and the arm's reveal of the body lines
  // it covered in the keys costs the rest. Skeletal interpolation halves the better path model's
  // distance at 10 degrees (0.36 of it) and more at 20 and 40.
  const fs::path truth = test::data_dir() / "kid/lineart/frame_0000.png";
  for (double degrees : {10.0, 20.0, 40.0}) {
    const ArmKeys k = turned_arm_keys(degrees);
    const TweenComparison c = compare_tween(k.a, k.b, truth, 0.5, k.edits, k.skeleton_a);
    ASSERT_TRUE(c.skeletal);
    ASSERT_TRUE(c.kort_skeletal);
    std::printf("arm turned +-%.0f: skeletal %.3f  spirals %.3f  linear %.3f  nearest %.3f; kort: skeletal %.3f  coons %.3f  "
                "linear %.3f\n", degrees, *c.skeletal, c.celkit, c.linear, c.nearest, *c.kort_skeletal, *c.kort_coons, *c.kort_linear);
    EXPECT_LT(*c.skeletal, 3.2) << degrees;
    EXPECT_LT(*c.skeletal, 0.55 * std::min(c.celkit, c.linear)) << degrees;
    EXPECT_LT(*c.skeletal, c.nearest) << degrees;
  }
}

TEST(SkeletalTween, KeyBsSkeletonIsFittedToTheArmsMotion) {
  // Key B's skeleton fitted from key A's through the correspondence recovers the turned arm.
  // Measured error of the shoulder and the hand: 0.54, 0.18 px (10 degrees); 1.22, 0.52 (20);
  // 0.26, 0.06 (40). The body's joints do not move and come out within 0.03 px. The shoulder is
  // the mean of the body's end, which stays, and the arm's, fitted through the sleeve's hatching,
  // which the turned and resampled copy does not trace alike (0.65 px at 20 degrees while the
  // hatching's light specks were traced as dots).
  for (double degrees : {10.0, 20.0, 40.0}) {
    const ArmKeys k = turned_arm_keys(degrees);
    const StrokeGraph a = read_tween_key(k.a), b = read_tween_key(k.b);
    const tween::TweenEdits edits = tween::read_tween_edits(k.edits);
    tween::TweenOptions o;
    o.skeletal = read_skeletons(k.skeleton_a, {}, a, edits, k.edits);
    const tween::SegmentedTween tw(a, b, o, edits);
    const tween::Skeleton& fitted = tw.direct().skeletal()->skeleton_b();
    const tween::Skeleton truth = tween::read_skeleton(k.skeleton_b);
    for (const auto& j : truth.joints) {
      const double error = cv::norm(fitted.joints[fitted.joint_index(j.id)].position - j.position);
      std::printf("%.0f degrees: %s off by %.3f px\n", degrees, j.id.c_str(), error);
      EXPECT_LT(error, 1.5) << degrees << " " << j.id;
    }
  }
}

TEST(SkeletalTween, JostcArmBendingAtTheElbow) {
  // jostc clean 2: an arm that bends at the elbow, key 1 held out. Its time between the keys is
  // not 1/2 (the held-out pose is near key B's), so each method is scored at its best t on a grid
  // of 0.5 to 0.9. Key A's skeleton is placed by hand (data/jostc/clean/skeletons/2-0.json), key
  // B's fitted. Measured best: skeletal 12.06, linear 20.48 (t = 0.75), spirals 28.87; at t = 1/2:
  // 56.24, 50.07, 64.59, and the nearest key 49.30. (Before the fit of key B's skeleton tried
  // three starts and kept the one whose matching costs least: 15.13 best, 54.02 at t = 1/2.)
  const fs::path d = test::data_dir() / "jostc/clean";
  double best_skeletal = 1e9, best_linear = 1e9, best_spirals = 1e9;
  for (double t = 0.5; t < 0.91; t += 0.05) {
    const TweenComparison c = compare_tween(d / "raster/2-0.png", d / "raster/2-2.png", d / "raster/2-1.png", t, {},
                                            d / "skeletons/2-0.json");
    best_skeletal = std::min(best_skeletal, *c.skeletal), best_linear = std::min(best_linear, c.linear);
    best_spirals = std::min(best_spirals, c.celkit);
  }
  std::printf("best over t: skeletal %.2f  linear %.2f  spirals %.2f\n", best_skeletal, best_linear, best_spirals);
  EXPECT_LT(best_skeletal, 13.0);
  EXPECT_LT(best_skeletal, best_linear);
  EXPECT_LT(best_skeletal, best_spirals);
}

TEST(SkeletalTween, OnKortsCorrespondenceJostcsArmBeatsLinearAtHalfTime) {
  // Kort's matcher finds more of the arm's chains than correspondence tracing, and the skeleton
  // then moves them on arcs. On a pair this loose Kort's Metropolis search turns on its seed
  // (at t = 1/2, seeds 1-4: 37.17, 39.29, 37.28, 32.50; at t = 0.75: 17.31, 18.49, 17.57, 27.70)
  // and on any speck of the keys, so the test takes the mean over seeds 1-4. Measured: at t = 1/2
  // 36.56 against Kort's own linear paths 41.99, BetweenIT + linear 50.07, the nearest key 49.30;
  // at t = 0.75 20.27 against Kort's linear 20.89.
  const fs::path d = test::data_dir() / "jostc/clean";
  constexpr int kSeeds = 4;
  const auto mean_over_seeds = [&](double t) {
    std::pair<double, double> skeletal_linear{0, 0};
    TweenComparison c;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      TweenMethods methods;
      methods.seed = static_cast<std::uint64_t>(seed);
      c = compare_tween(d / "raster/2-0.png", d / "raster/2-2.png", d / "raster/2-1.png", t, {}, d / "skeletons/2-0.json", {},
                        methods);
      EXPECT_TRUE(c.kort_skeletal.has_value());
      skeletal_linear.first += c.kort_skeletal.value_or(1e9) / kSeeds;
      skeletal_linear.second += c.kort_linear.value_or(0) / kSeeds;
    }
    return std::pair{skeletal_linear, c};
  };
  const auto [half, half_run] = mean_over_seeds(0.5);
  EXPECT_LT(half.first, 40.0);
  EXPECT_LT(half.first, half.second);
  EXPECT_LT(half.first, half_run.linear);
  EXPECT_LT(half.first, half_run.nearest);
  const auto [late, late_run] = mean_over_seeds(0.75);
  EXPECT_LT(late.first, 22.0);
  EXPECT_LT(late.first, late.second);
  EXPECT_LT(late.first, late_run.nearest);
}

TEST(SkeletonProposal, FindsTheArmOfJostc2AndTheBonesMostlyWhereAHandPutsThem) {
  // The proposal against the hand-placed skeleton of the same key. Measured: 3 bones and 4 joints,
  // as placed by hand; fingertip 4 px, elbow 3 px and shoulder 23 px from the hand's (the
  // proposal's shoulder is where the sleeve's open end was closed); its wrist lies at the
  // knuckles, 67 px from the hand's, the one joint to correct.
  const fs::path d = test::data_dir() / "jostc/clean";
  const SkeletonProposal p = propose_skeleton(read_tween_key(d / "raster/2-0.png"));
  const tween::Skeleton hand = tween::read_skeleton(d / "skeletons/2-0.json");
  EXPECT_EQ(p.skeleton.bones.size(), 3u);
  EXPECT_EQ(p.skeleton.joints.size(), 4u);
  const auto nearest = [&](const std::string& id) {
    double best = 1e9;
    for (const auto& j : p.skeleton.joints) best = std::min(best, cv::norm(j.position - hand.joints[hand.joint_index(id)].position));
    std::printf("%s: nearest proposed joint %.1f px away\n", id.c_str(), best);
    return best;
  };
  EXPECT_LT(nearest("fingertip"), 10);
  EXPECT_LT(nearest("elbow"), 10);
  EXPECT_LT(nearest("shoulder"), 30);
  nearest("wrist");
}

TEST(SkeletonProposal, AnUncorrectedProposalStillBeatsLinearTrajectoriesOnJostc2) {
  // Measured with the proposed skeleton of key 0 as it is: at t = 1/2 47.88 (the hand-placed
  // one: 56.24; BetweenIT + linear 50.07, the nearest key 49.30); at t = 0.75 11.95 (hand-placed
  // 12.06, linear 20.48). Its fit of key B's skeleton starts best from key A's skeleton unmoved:
  // from each bone's own motion, which turns the forearm's parallel lines by a quarter turn, it
  // was 43.36 at t = 1/2 and 21.12 at t = 0.75.
  const fs::path d = test::data_dir() / "jostc/clean";
  const fs::path dir = test::scratch_dir("proposal");
  run_skeleton_proposal(d / "raster/2-0.png", dir / "s.json");
  EXPECT_TRUE(fs::exists(dir / "s.png"));
  const TweenComparison half = compare_tween(d / "raster/2-0.png", d / "raster/2-2.png", d / "raster/2-1.png", 0.5, {}, dir / "s.json");
  const TweenComparison late = compare_tween(d / "raster/2-0.png", d / "raster/2-2.png", d / "raster/2-1.png", 0.75, {}, dir / "s.json");
  std::printf("proposed skeleton: %.2f at t = 1/2 (nearest key %.2f, linear %.2f), %.2f at t = 0.75 (linear %.2f)\n",
              *half.skeletal, half.nearest, half.linear, *late.skeletal, late.linear);
  EXPECT_LT(*half.skeletal, half.linear);
  EXPECT_LT(*half.skeletal, half.nearest);
  EXPECT_LT(*late.skeletal, 0.7 * late.linear);
}

}  // namespace
}  // namespace celkit::pipeline
