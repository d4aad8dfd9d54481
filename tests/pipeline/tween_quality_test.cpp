// Vector inbetweens of real keys against the drawing held out between them, scored by
// AnimeInbet's Chamfer distance (x 1e5) with the baselines in the same run. Figures in the
// comments are those measured when the test was written; the bounds allow 2 % for drift.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <celkit/pipeline/evaluate_tween.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/pipeline/tween_keys.h>
#include <celkit/tween/stroke_tween.h>
#include "support/test_support.h"

namespace celkit::pipeline {
namespace {

TweenComparison compare(const std::string& a, const std::string& b, const std::string& truth) {
  const auto d = test::data_dir();
  const TweenComparison c = compare_tween(d / a, d / b, d / truth, 0.5);
  std::printf("%s: %zu of %zu matched; celkit %.3f  linear %.3f  dissolve %.3f  nearest %.3f\n", truth.c_str(), c.matched,
              c.strokes_a, c.celkit, c.linear, c.dissolve, c.nearest);
  return c;
}

TEST(TweenQuality, KidTrueCentrelinesToTheHeldOutFrame) {
  const auto c = compare("kid/vector_gt/frame_0000_centerlines.svg", "kid/vector_gt/frame_0060_centerlines.svg",
                         "kid/lineart/frame_0030.png");
  EXPECT_EQ(c.matched, 123u);       // every stroke
  EXPECT_LT(c.celkit, 7.40);        // measured 7.165 (the keys drawn 2 px wide, antialiased)
  EXPECT_LT(c.celkit, c.dissolve);  // 10.94
  EXPECT_LT(c.celkit, c.nearest);   // 8.29
  // Linear trajectories measured 6.99 here: the kid's motion is nearly a translation, and the
  // intrinsic shape interpolation of Sec. 3.4.2 costs a little against a plain blend of shapes.
  EXPECT_LT(c.celkit, c.linear * 1.03);
}

TEST(TweenQuality, KidScansVectorizedToTheHeldOutFrame) {
  // The keys vectorized onto their ink (cross_section.h) and drawn antialiased as the scans are:
  // the inbetween is nearer the true frame than either key.
  const auto c = compare("kid/lineart/frame_0000.png", "kid/lineart/frame_0060.png", "kid/lineart/frame_0030.png");
  EXPECT_LT(c.celkit, 1.00);                // measured 0.952, with the faint hatching traced
  EXPECT_LT(c.celkit, 1.01 * c.linear);     // 0.978: on this near-translation the two tie
  EXPECT_LT(c.celkit, c.dissolve);          // 2.96
  EXPECT_LT(c.celkit, c.nearest);   // 1.789, the nearer key's scan itself
}

// The same inbetweens drawn with the scans' own ink (core/key_ink.h) instead of their strokes:
// the redraw's error (its strokes' weight, antialiasing and darkness against the scan's) is gone,
// and what remains is the motion's. Kort's matcher with Coons paths, which matches the kid's
// chains best (10 pairs at t = 1/2: mean 0.372 with the scans' ink, 0.614 drawn; nearest key
// 0.832, cross-dissolve 1.048). A stroke that hardly moves and whose match the keys' ink
// contradicts keeps each key's ink in place, dissolved (key_ink.h): 0.413 before. The frames
// between the keys are the kid's clean line art, as kept for `celkit calm` in kid/sketchy/truth/.
struct KortWithInk {
  TweenComparison c;
  double ink = 0;  // Kort + Coons drawn with the scans' ink
};

KortWithInk kort_with_ink(const std::string& a, const std::string& b, const std::string& truth) {
  const std::string art = "kid/sketchy/truth/";
  KortWithInk k{compare(art + a, art + b, art + truth)};
  k.ink = k.c.key_ink.at("kort + coons");
  std::printf("kort + coons: %.3f drawn, %.3f with the scans' ink\n", *k.c.kort_coons, k.ink);
  return k;
}

// The ink under `share` of the strokes drawn, and under both baselines.
void expect_ink_beats_drawn_and_baselines(const KortWithInk& k, double share) {
  EXPECT_LT(k.ink, share * *k.c.kort_coons);
  EXPECT_LT(k.ink, k.c.nearest);
  EXPECT_LT(k.ink, k.c.dissolve);
}

TEST(TweenQuality, KidScansInbetweenDrawnWithTheScansInk) {
  const KortWithInk c = kort_with_ink("frame_0000.png", "frame_0030.png", "frame_0015.png");
  EXPECT_LT(c.ink, 0.42);  // measured 0.39; 0.59 drawn, nearest key 1.48, dissolve 1.50
  expect_ink_beats_drawn_and_baselines(c, 0.85);
  const KortWithInk d = kort_with_ink("frame_0025.png", "frame_0045.png", "frame_0035.png");
  EXPECT_LT(d.ink, 0.24);  // measured 0.22; 0.47 drawn, nearest key 0.58, dissolve 0.63
  expect_ink_beats_drawn_and_baselines(d, 0.85);
  // BetweenIT's spirals gain too: 0.70 with the ink against 0.95 drawn on frames 0 and 60.
  const auto e = compare("kid/lineart/frame_0000.png", "kid/lineart/frame_0060.png", "kid/lineart/frame_0030.png");
  EXPECT_LT(e.key_ink.at("betweenit + spiral"), 0.8 * e.celkit);
  // Keys 4 frames apart, where the kid hardly moves: the vector inbetween drawn with the ink beats
  // holding a key, and comes near the cross-dissolve, which is exact wherever nothing moves.
  const KortWithInk f = kort_with_ink("frame_0010.png", "frame_0014.png", "frame_0012.png");
  EXPECT_LT(f.ink, 0.14);                // measured 0.12; 0.52 drawn
  EXPECT_LT(f.ink, f.c.nearest);         // 0.15
  EXPECT_LT(f.ink, 1.2 * f.c.dissolve);  // 0.11
}

TEST(TweenQuality, JostcSequence4Key1HeldOut) {
  // 31 of 41 strokes match; linear trajectories do better here (59.83). The inbetween is drawn
  // in the keys' fitted appearance (line_appearance.h: these scans' lines are grey, 0.58 dark,
  // with edges blurred 0.75 px); drawn black and crisp it measured 68.81 (linear 61.31): the
  // soft edge that brings each key's own redraw nearer its scan (11.2 -> 7.4) also widens the
  // strokes the inbetween misplaces.
  const auto c = compare("jostc/clean/raster/4-0.png", "jostc/clean/raster/4-2.png", "jostc/clean/raster/4-1.png");
  EXPECT_LT(c.celkit, 72.5);        // measured 71.65
  EXPECT_LT(c.celkit, c.nearest);   // 82.84
  EXPECT_LT(c.celkit, c.dissolve);  // 97.93
}

TEST(TweenQuality, JostcSequence2Key1HeldOut) {
  // Not a tight pair: the hand turns and changes pose, and holding the nearer key (49.30) beats
  // every trajectory; linear trajectories do better here too.
  // It was 65.23 (linear 54.69) before the vectorizer resolved cusps (graph_cleanup.h): one
  // finger tip of key 2-2 became a cusp instead of a junction and a spur, and on so loose a
  // pair that changes which strokes match; 71.98 before the keys' appearance was fitted; 73.01
  // before the widths were measured on the ink's smooth boundary (cross_section.h), which makes
  // key 2-2's elbow bend a corner and its stroke two: 19 strokes match, linear 76.36; 85.38
  // before T-junctions were placed where the drawn lines cross (junction_placement.h), which moves
  // thirteen of the two keys' nodes by 0.4-2.4 px: 20 strokes match, linear 120.70.
  const auto c = compare("jostc/clean/raster/2-0.png", "jostc/clean/raster/2-2.png", "jostc/clean/raster/2-1.png");
  EXPECT_LT(c.celkit, 113.0);       // measured 112.16
  EXPECT_LT(c.celkit, c.dissolve);  // 136.83
}

// The kid's true centrelines turned by 40 degrees about the picture's centre as key B, the 20
// degree turn as the truth: along the spirals the drawing turns rigidly, while linear
// trajectories cut the corner and shrink it. The matching must see through the global turn.
TEST(TweenQuality, ATurnedRealDrawingStaysRigidAlongTheSpirals) {
  const StrokeGraph key = stroke_graph_from_svg(test::data_dir() / "kid/vector_gt/frame_0000_centerlines.svg");
  const cv::Point2d centre(key.width / 2.0, key.height / 2.0);
  const auto turned = [&](double degrees) {
    StrokeGraph g = key;
    const double a = degrees * CV_PI / 180, c = std::cos(a), s = std::sin(a);
    const auto turn = [&](cv::Point2d p) {
      const cv::Point2d d = p - centre;
      return centre + cv::Point2d(c * d.x - s * d.y, s * d.x + c * d.y);
    };
    for (auto& n : g.nodes) n.position = turn(n.position);
    for (auto& st : g.strokes)
      for (auto& v : st.points) v.position = turn(v.position);
    return g;
  };
  const StrokeGraph b = turned(40), truth = turned(20);
  const cv::Mat truth_art = render_line_art(truth);
  const double spiral = animeinbet_chamfer(render_line_art(tween::StrokeTween(key, b).at(0.5)), truth_art);
  tween::TweenOptions linear;
  linear.linear = true;
  const double straight = animeinbet_chamfer(render_line_art(tween::StrokeTween(key, b, linear).at(0.5)), truth_art);
  std::printf("turned 40 degrees, truth at 20: spirals %.2f, linear %.2f\n", spiral, straight);

  EXPECT_EQ(tween::StrokeTween(key, b).matching().matches().size(), key.strokes.size());
  EXPECT_LT(spiral, 3.9);              // measured 3.68: 121 of 123 strokes matched to themselves
  EXPECT_LT(spiral, 0.25 * straight);  // linear measured 21.11
}

}  // namespace
}  // namespace celkit::pipeline
