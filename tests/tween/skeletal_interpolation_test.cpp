// Skeletal interpolation (TweenMaker Sec. 3) on cases with exact answers: skeletal coordinates,
// the bone fit of eqs. 2-4 (trimmed), joints on their bones' arcs or sketched paths, and strokes
// carried by a rigidly articulated skeleton.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/tween/joint_motion.h>
#include <celkit/tween/skeletal_interpolation.h>
#include <celkit/tween/skeleton.h>
#include <celkit/tween/skeleton_fit.h>
#include "support/test_support.h"

namespace celkit::tween {
namespace {

cv::Point2d rotate(cv::Point2d p, cv::Point2d centre, double degrees) {
  const double a = degrees * CV_PI / 180, c = std::cos(a), s = std::sin(a);
  const cv::Point2d d = p - centre;
  return centre + cv::Point2d(c * d.x - s * d.y, s * d.x + c * d.y);
}

// An arm: shoulder, elbow, wrist; two bones.
Skeleton arm(cv::Point2d shoulder, cv::Point2d elbow, cv::Point2d wrist) {
  Skeleton s;
  s.joints = {{"shoulder", shoulder}, {"elbow", elbow}, {"wrist", wrist}};
  s.bones = {{"upper", 0, 1}, {"fore", 1, 2}};
  return s;
}

TEST(SkeletalCoordinates, RoundTripAndMeaning) {
  const cv::Point2d j0(10, 20), j1(40, 60);  // length 50
  const cv::Point2d s = skeletal_coordinates({25, 40}, j0, j1);
  EXPECT_NEAR(s.x, 0.5, 1e-12);  // the bone's middle
  EXPECT_NEAR(s.y, 0.0, 1e-12);
  const cv::Point2d q(3, 77);
  const cv::Point2d back = from_skeletal_coordinates(skeletal_coordinates(q, j0, j1), j0, j1);
  EXPECT_NEAR(back.x, q.x, 1e-9);
  EXPECT_NEAR(back.y, q.y, 1e-9);
  // A bone twice as long carries the point twice as far (squash and stretch).
  const cv::Point2d far = from_skeletal_coordinates(skeletal_coordinates(q, j0, j1), j0, j0 + 2 * (j1 - j0));
  EXPECT_NEAR(cv::norm(far - j0), 2 * cv::norm(q - j0), 1e-9);
}

TEST(BoneFit, RecoversASimilarityExactlyAndTrimsWrongPairs) {
  const cv::Point2d j0(100, 100), j1(200, 130);
  const auto motion = [](cv::Point2d p) { return 1.2 * rotate(p, {150, 150}, 35) + cv::Point2d(-20, 7); };
  for (int seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::vector<BoneCorrespondence> points;
    cv::RNG rng(seed);
    for (int i = 0; i < 60; ++i) {
      const double x = rng.uniform(80.0, 220.0), y = rng.uniform(80.0, 160.0);  // in this order on every compiler
      points.push_back({skeletal_coordinates({x, y}, j0, j1), motion({x, y})});
    }
    auto ends = fit_bone(points);
    ASSERT_TRUE(ends);
    EXPECT_LT(cv::norm(ends->first - motion(j0)), 1e-6);
    EXPECT_LT(cv::norm(ends->second - motion(j1)), 1e-6);
    // A quarter of the pairs wrong by tens of pixels, all the same way: trimmed away.
    for (int i = 0; i < 15; ++i) {
      const double dx = rng.uniform(20.0, 60.0), dy = rng.uniform(-60.0, -20.0);
      points[i].q += cv::Point2d(dx, dy);
    }
    ends = fit_bone(points);
    ASSERT_TRUE(ends);
    EXPECT_LT(cv::norm(ends->first - motion(j0)), 1e-6);
    EXPECT_LT(cv::norm(ends->second - motion(j1)), 1e-6);
  }
}

TEST(BoneFit, PointsOnOneLineFitTheSimilarityAndOnePointFitsNothing) {
  const cv::Point2d j0(0, 0), j1(10, 0);
  std::vector<BoneCorrespondence> points;
  for (double u : {0.0, 0.3, 0.7, 1.0}) points.push_back({{u, 0.2}, rotate({10 * u, 2}, {0, 0}, 90) + cv::Point2d(5, 5)});
  const auto ends = fit_bone(points);  // the affine of eq. 2 is singular here
  ASSERT_TRUE(ends);
  EXPECT_LT(cv::norm(ends->first - cv::Point2d(5, 5)), 1e-9);
  EXPECT_LT(cv::norm(ends->second - cv::Point2d(5, 15)), 1e-9);
  EXPECT_FALSE(fit_bone({points.front()}));
}

TEST(SkeletonFit, SharedJointsAreAveragedAndUnfittedJointsMoveGlobally) {
  const Skeleton a = arm({0, 0}, {100, 0}, {200, 0});
  std::vector<std::vector<BoneCorrespondence>> attached(2);
  // The upper arm's points say the elbow is at (100, 10); the forearm's say (100, 20).
  for (double u : {0.0, 0.5, 1.0})
    for (double v : {-0.1, 0.1}) {
      attached[0].push_back({{u, v}, cv::Point2d(100 * u, 100 * v + 10 * u)});
      attached[1].push_back({{u, v}, cv::Point2d(100 + 100 * u, 20 + 100 * v)});
    }
  const Skeleton b = fit_skeleton(a, attached, cv::Matx23d(1, 0, 0, 0, 1, 0));
  EXPECT_LT(cv::norm(b.joints[1].position - cv::Point2d(100, 15)), 1e-6);
  // No points at all: every joint moves by the global motion.
  const Skeleton moved = fit_skeleton(a, {}, cv::Matx23d(1, 0, 5, 0, 1, -3));
  EXPECT_LT(cv::norm(moved.joints[2].position - cv::Point2d(205, -3)), 1e-12);
}

TEST(JointMotion, BonesTurnAboutTheirJointsAtTheirLengths) {
  // The arm turns 60 degrees about the shoulder while the elbow bends by 30 more: at t = 1/2 the
  // upper arm has turned 30 and the forearm 45 (the shoulder, which does not move, is the root).
  const cv::Point2d s(50, 50);
  const Skeleton a = arm(s, {150, 50}, {250, 50});
  const cv::Point2d elbow_b = rotate({150, 50}, s, 60);
  const Skeleton b = arm(s, elbow_b, elbow_b + rotate({100, 0}, {0, 0}, 90));
  const JointMotion motion(a, b);
  const auto half = motion.at(0.5);
  EXPECT_LT(cv::norm(half[0] - s), 1e-9);
  EXPECT_LT(cv::norm(half[1] - rotate({150, 50}, s, 30)), 1e-9);
  EXPECT_LT(cv::norm(half[2] - (half[1] + rotate({100, 0}, {0, 0}, 45))), 1e-9);
  for (double t : {0.0, 0.2, 0.7, 1.0}) {
    const auto j = motion.at(t);
    EXPECT_NEAR(cv::norm(j[1] - j[0]), 100, 1e-9);  // a straight line would shorten it
    EXPECT_NEAR(cv::norm(j[2] - j[1]), 100, 1e-9);
  }
  EXPECT_LT(cv::norm(motion.at(1)[2] - b.joints[2].position), 1e-9);
}

TEST(JointMotion, ASketchedPathIsFollowedAtEvenSpeed) {
  Skeleton a = arm({0, 0}, {100, 0}, {200, 0});
  Skeleton b = arm({0, 0}, {100, 0}, {200, 100});
  // The wrist's path: a straight sketch bowed nowhere, so the fitted Bezier is the chord.
  a.paths[2] = {{200, 0}, {200, 50}, {200, 100}};
  const JointMotion motion(a, b);
  EXPECT_LT(cv::norm(motion.at(0.5)[2] - cv::Point2d(200, 50)), 1e-6);
  EXPECT_LT(cv::norm(motion.at(0.25)[2] - cv::Point2d(200, 25)), 0.5);
}

TEST(CubicBezier, FitsASampledCurveAndKeepsItsEnds) {
  const std::array<cv::Point2d, 4> truth{cv::Point2d(0, 0), {30, 80}, {90, 80}, {120, 0}};
  const Polyline sketch = sample_bezier(truth, 40);
  const auto fitted = fit_cubic_bezier(sketch);
  EXPECT_EQ(fitted[0], truth[0]);
  EXPECT_EQ(fitted[3], truth[3]);
  const Polyline again = sample_bezier(fitted, 200);
  for (const auto& p : sketch) {
    double nearest = 1e9;
    for (const auto& q : again) nearest = std::min(nearest, cv::norm(p - q));
    EXPECT_LT(nearest, 1.0);
  }
}

TEST(SkeletalInterpolation, ARigidlyArticulatedMotionIsExact) {
  // Two strokes along an arm that swings 50 degrees about the shoulder and bends 20 more at the
  // elbow, each on one bone (away from the elbow, where vertices blend). Key B's strokes are key
  // A's carried by the skeleton, so every inbetween must be the arm posed part way, exactly.
  const cv::Point2d s(100, 100), e(200, 100), w(300, 100);
  const Skeleton a = arm(s, e, w);
  const auto pose = [&](double t) {
    const cv::Point2d et = rotate(e, s, 50 * t);
    return std::pair{et, et + rotate(w - e, {0, 0}, 70 * t)};
  };
  const auto carry = [&](cv::Point2d p, double t) {  // rigid per bone, by which side of the elbow
    const auto [et, wt] = pose(t);
    if (p.x <= e.x) return rotate(p, s, 50 * t);
    return et + rotate(p - e, {0, 0}, 70 * t);
  };
  Polyline upper, fore;
  for (int i = 0; i <= 20; ++i) upper.push_back({110 + 3.0 * i, 92});
  for (int i = 0; i <= 20; ++i) fore.push_back({230 + 3.0 * i, 108});
  std::vector<Polyline> keys_b;
  for (const auto* line : {&upper, &fore}) {
    Polyline b;
    for (const auto& p : *line) b.push_back(carry(p, 1));
    keys_b.push_back(b);
  }
  SkeletalOptions o{a, std::nullopt, {}};
  const SkeletalInterpolation sk(o, {{0, &upper, &keys_b[0]}, {1, &fore, &keys_b[1]}}, cv::Matx23d(1, 0, 0, 0, 1, 0));
  EXPECT_TRUE(sk.fitted_b());
  const auto [e1, w1] = pose(1);
  EXPECT_LT(cv::norm(sk.skeleton_b().joints[1].position - e1), 1e-6);
  EXPECT_LT(cv::norm(sk.skeleton_b().joints[2].position - w1), 1e-6);
  for (double t : {0.0, 0.3, 0.5, 1.0}) {
    for (std::size_t c = 0; c < 2; ++c) {
      const Polyline line = sk.stroke_at(c, t);
      const Polyline& from = c ? fore : upper;
      for (std::size_t i = 0; i < line.size(); ++i) EXPECT_LT(cv::norm(line[i] - carry(from[i], t)), 1e-6) << c << " " << i;
    }
  }
}

TEST(SkeletalInterpolation, AnOutlineAcrossTheElbowBendsWithoutTearing) {
  // The outer outline of an elbow that bends 90 degrees, one stroke over both bones, drawn round
  // the bend in key B. Vertices 1 px apart in both keys stay close in every inbetween: each near
  // the joint follows both bones, blended. Followed by its nearest bone alone, the vertices on
  // either side of the bisector parted by 2.57, 3.03 and 2.11 px at these times (measured).
  const Skeleton a = arm({0, 0}, {100, 0}, {200, 0});
  const Skeleton b = arm({0, 0}, {100, 0}, {100, 100});
  Polyline outline, bent;
  for (int i = 0; i <= 100; ++i) outline.push_back({50.0 + i, -10});
  const double arc = 10 * CV_PI / 2;
  for (const auto& p : outline) {
    const double beyond = p.x - 100;
    if (beyond <= 0) bent.push_back(p);
    else if (beyond < arc) bent.push_back(cv::Point2d(100, 0) + 10 * cv::Point2d(std::sin(beyond / 10), -std::cos(beyond / 10)));
    else bent.push_back({110, beyond - arc});
  }
  const SkeletalInterpolation sk({a, b, {}}, {{0, &outline, &bent}}, cv::Matx23d(1, 0, 0, 0, 1, 0));
  for (double t : {0.25, 0.5, 0.75}) {
    const Polyline line = sk.stroke_at(0, t);
    double widest = 0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) widest = std::max(widest, cv::norm(line[i + 1] - line[i]));
    std::printf("t %.2f: widest gap %.3f px\n", t, widest);
    EXPECT_LT(widest, 2.0) << t;
  }
}

TEST(SkeletalInterpolation, AnAttachmentToAMissingBoneIsRefused) {
  const Skeleton a = arm({0, 0}, {100, 0}, {200, 0});
  const Polyline line{{10, 0}, {20, 0}};
  SkeletalOptions o{a, std::nullopt, {{0, {"tail"}}}};
  EXPECT_THROW(SkeletalInterpolation(o, {{0, &line, &line}}, cv::Matx23d(1, 0, 0, 0, 1, 0)), InputError);
}

std::string error_of(const std::string& json) {
  const auto path = test::scratch_dir("skeleton") / "s.json";
  std::ofstream(path) << json;
  try {
    read_skeleton(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SkeletonFile, ReadsWritesAndRefusesWhatIsNoSkeleton) {
  const std::string ok = R"({"joints": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 10, "y": 0}],
                             "bones": [{"id": "ab", "joints": ["a", "b"]}], "paths": {"b": [[10, 0], [5, 5], [0, 10]]}})";
  const auto path = test::scratch_dir("skeleton_ok") / "s.json";
  std::ofstream(path) << ok;
  const Skeleton s = read_skeleton(path);
  EXPECT_EQ(skeleton_json(s)["paths"]["b"].size(), 3u);
  const auto names = [](const std::string& what, const std::string& id) {
    return what.find("s.json") != std::string::npos && what.find(id) != std::string::npos && what.find('\n') == std::string::npos;
  };
  EXPECT_TRUE(names(error_of(R"({"joints": [{"id": "a", "x": 0, "y": 0}], "bones": [{"id": "ab", "joints": ["a", "zz"]}]})"), "zz"));
  EXPECT_TRUE(names(error_of(R"({"joints": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 0.1, "y": 0}],
                                 "bones": [{"id": "ab", "joints": ["a", "b"]}]})"), "\"ab\" has length 0"));
  EXPECT_TRUE(names(error_of(R"({"joints": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 9, "y": 0}],
                                 "bones": [{"id": "ab", "joints": ["a", "b"]}], "paths": {"q": [[0, 0], [1, 1]]}})"), "\"q\""));
  EXPECT_TRUE(names(error_of(R"({"joints": [{"id": "a", "x": 0, "y": 0}, {"id": "a", "x": 9, "y": 0}], "bones": []})"), "\"a\""));
  EXPECT_TRUE(names(error_of(R"({"joints": [{"id": "a", "x": 1e300, "y": 0}], "bones": []})"), "\"a\""));
  EXPECT_TRUE(names(error_of(R"([1, 2])"), "skeleton"));
  Skeleton other = s;
  other.joints[1].id = "c";
  try {
    check_same_rig(s, other, "b.json");
    ADD_FAILURE() << "different ids accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.json: joint \"c\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace celkit::tween
