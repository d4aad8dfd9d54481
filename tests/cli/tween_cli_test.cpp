// `celkit tween` end to end on the kid's scans, and its answers to bad input.
#include <algorithm>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/stroke_graph.h>
#include <celkit/pipeline/evaluate_tween.h>
#include <celkit/tween/skeleton.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::run_celkit;

using test::kid;

TEST(TweenCli, WritesGraphsSvgPngOnionSheetAndManifest) {
  const auto dir = test::scratch_dir("tween");
  const auto r = run_celkit("tween " + kid("lineart/frame_0000.png") + " " + kid("lineart/frame_0060.png") +
                            " --timing 0.25,0.5 -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"tween_01.json", "tween_02.svg", "tween_02.png", "key_a.json", "onion.png", "manifest.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  const StrokeGraph g = read_stroke_graph(dir / "out" / "tween_02.json");  // validates
  EXPECT_GT(g.strokes.size(), 300u);
  const cv::Mat png = read_image(dir / "out" / "tween_02.png");
  EXPECT_EQ(png.size(), cv::Size(576, 1008));
  // Drawn with the scans' ink: measured 0.70 (its strokes drawn 0.95; the nearest key 1.79).
  EXPECT_LT(pipeline::animeinbet_chamfer(png, read_image(kid("lineart/frame_0030.png"))), 0.75);
  const auto manifest = read_json(dir / "out" / "manifest.json");
  bool listed = false;
  for (const auto& o : manifest["outputs"])
    listed |= o["path"] == "tween_02.png" && o["t"].get<double>() == 0.5 && o["drawn_with"] == "scans' ink";
  EXPECT_TRUE(listed);
  // A vector key and a scan: no ink to carry from the vector key, so the strokes are drawn.
  const auto mixed = run_celkit("tween " + kid("lineart/frame_0000.png") + " " + (dir / "out" / "key_b.json").string() +
                                " --timing 0.5 -o " + (dir / "mixed").string());
  ASSERT_EQ(mixed.exit_code, 0) << mixed.output;
  const auto strokes = run_celkit("tween " + kid("lineart/frame_0000.png") + " " + kid("lineart/frame_0060.png") +
                                  " --timing 0.5 --draw strokes -o " + (dir / "strokes").string());
  ASSERT_EQ(strokes.exit_code, 0) << strokes.output;
  for (const char* run : {"mixed", "strokes"}) {
    bool drawn = false;
    const auto run_manifest = read_json(dir / run / "manifest.json");
    for (const auto& o : run_manifest["outputs"]) drawn |= o["path"] == "tween_01.png" && o["drawn_with"] == "strokes";
    EXPECT_TRUE(drawn) << run;
  }
  // The same inbetween's strokes drawn as the keys look: measured 0.95, against 0.70 with the ink.
  const double drawn = pipeline::animeinbet_chamfer(read_image(dir / "strokes" / "tween_01.png"), read_image(kid("lineart/frame_0030.png")));
  EXPECT_LT(drawn, 1.02);
  EXPECT_LT(pipeline::animeinbet_chamfer(png, read_image(kid("lineart/frame_0030.png"))), drawn);
}

TEST(TweenCli, SvgKeysFromAnEditorTweenTheirShapesAndCurves) {
  // A group's translate, a circle, a quadratic with its smooth continuation, a rounded rectangle:
  // three strokes a key, each moved a few pixels. At t = 1/2 the circle is halfway: its drawn
  // ring centres on (95, 92.5) between (90, 90) and (100, 95), radius 31 between 30 and 32; in
  // pixel coordinates (pixel centres at integers, half a unit off the SVG's) at (94.5, 92).
  const auto dir = test::scratch_dir("tween_svg");
  const auto key = [&](const std::string& name, int dx, int dy, int r, int q) {
    std::ofstream(dir / name) << R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="200" height="200" viewBox="0 0 200 200">)svg"
                              << "<g transform=\"translate(" << dx << " " << dy << ")\"><circle cx=\"50\" cy=\"50\" r=\"" << r
                              << "\"/><path d=\"M20 140 q40 -" << q << " 80 0 t80 0\"/></g>"
                              << R"svg(<rect x="120" y="20" width="50" height="40" rx="8"/></svg>)svg";
    return (dir / name).string();
  };
  const std::string a = key("a.svg", 40, 40, 30, 40), b = key("b.svg", 50, 45, 32, 50);
  const auto r = run_celkit("tween " + a + " " + b + " --timing 0.5 -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto manifest = read_json(dir / "out" / "manifest.json");
  EXPECT_EQ(manifest["strokes_a"], 3);
  EXPECT_EQ(manifest["matched"], 3);
  const StrokeGraph half = read_stroke_graph(dir / "out" / "tween_01.json");
  ASSERT_EQ(half.strokes.size(), 3u);
  double best = 1e9;  // the stroke nearest a ring of radius 31 about (94.5, 92)
  for (const Stroke& s : half.strokes) {
    double worst = 0;
    for (const StrokeVertex& v : s.points) worst = std::max(worst, std::abs(cv::norm(v.position - cv::Point2d(94.5, 92)) - 31));
    best = std::min(best, worst);
  }
  EXPECT_LT(best, 0.2) << best;
}

TEST(TweenCli, BadInputIsOneLineAndWritesNothing) {
  const auto dir = test::scratch_dir("tween_errors");
  write_image(dir / "small.png", cv::Mat(100, 80, CV_8U, cv::Scalar(255)));
  std::ofstream(dir / "bad_edits.json") << R"({"breakdown": {"t": 2, "key": "x.json"}})";
  // SVG keys beyond the stroke graph's limits: a canvas of a million pixels square, a point
  // at 1e300 (which would be drawn and written as it is).
  std::ofstream(dir / "vast.svg") << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1000000 1000000">)"
                                  << R"(<path d="M1 1 L2 2"/></svg>)";
  std::ofstream(dir / "far.svg") << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">)"
                                 << R"(<path d="M1e300 1 L2 2"/><path d="M10 10 L20 20"/></svg>)";
  const fs::path out = dir / "out";
  const auto tween = [&](const std::string& key_b, const std::string& extra) {
    return "tween " + kid("lineart/frame_0000.png") + " " + key_b + " " + extra + " -o " + out.string();
  };
  test::expect_input_errors({{tween(kid("lineart/frame_0060.png"), "--timing 1.5"), "timing"},
                             {tween((dir / "small.png").string(), ""), "small.png"},
                             {tween(kid("lineart/frame_0060.png"), "--edits " + (dir / "bad_edits.json").string()),
                              "bad_edits.json"},
                             {"tween " + (dir / "vast.svg").string() + " " + (dir / "vast.svg").string() + " -o " + out.string(),
                              "vast.svg"},
                             {"tween " + (dir / "far.svg").string() + " " + (dir / "far.svg").string() + " -o " + out.string(),
                              "far.svg"}},
                            out);
}

std::string jostc(const std::string& rest) { return (test::data_dir() / "jostc/clean" / rest).string(); }

TEST(TweenCli, SkeletalInterpolationWritesTheFittedSkeletonAndAttachments) {
  const auto dir = test::scratch_dir("tween_skeletal");
  const auto r = run_celkit("tween " + jostc("raster/2-0.png") + " " + jostc("raster/2-2.png") + " --skeleton-a " +
                            jostc("skeletons/2-0.json") + " --timing 0.8 -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("skeleton_b.json"), std::string::npos) << r.output;
  const tween::Skeleton b = tween::read_skeleton(dir / "out" / "skeleton_b.json");  // validates
  ASSERT_EQ(b.joints.size(), 4u);
  // The elbow moves little between these keys (fitted 31 px away); the fingertip swings about
  // 100 px left.
  const tween::Skeleton a = tween::read_skeleton(jostc("skeletons/2-0.json"));
  EXPECT_LT(cv::norm(b.joints[1].position - a.joints[1].position), 40);
  EXPECT_GT(a.joints[3].position.x - b.joints[3].position.x, 60);
  const auto manifest = read_json(dir / "out" / "manifest.json");
  EXPECT_EQ(manifest["path_model"], "skeletal");
  EXPECT_TRUE(manifest["skeletal"]["b_fitted"].get<bool>());
  std::set<std::string> bones;
  for (const auto& stroke : manifest["skeletal"]["attachment"])
    for (const auto& run : stroke["bones"]) bones.insert(run["bone"].get<std::string>());
  EXPECT_EQ(bones, (std::set<std::string>{"upper_arm", "forearm", "hand"}));
  const auto& tip = manifest["skeletal"]["joint_paths"]["fingertip"];
  ASSERT_EQ(tip.size(), 24u);
  EXPECT_NEAR(tip.back()[0].get<double>(), b.joints[3].position.x, 1e-6);  // ends on key B's skeleton
  // eval tween puts the skeletal method beside the others.
  const auto e = run_celkit("eval tween " + jostc("raster/2-0.png") + " " + jostc("raster/2-2.png") + " --truth " +
                            jostc("raster/2-1.png") + " --t 0.8 --skeleton-a " + jostc("skeletons/2-0.json"));
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_NE(e.output.find("celkit (skeletal)"), std::string::npos) << e.output;
}

TEST(TweenCli, KortsMatcherMovesItsChainsByTheSkeleton) {
  // The same arm on Kort's correspondence: key B's skeleton fitted to the chains' mapping, a run
  // of vertices per key A stroke. Measured at t = 0.75, drawn with the scans' ink: 16.69 (its
  // strokes drawn 17.31; Kort's own linear paths 17.54; the nearest key 49.30; see
  // tests/pipeline/skeletal_tween_test.cpp).
  const auto dir = test::scratch_dir("tween_kort_skeletal");
  const auto r = run_celkit("tween " + jostc("raster/2-0.png") + " " + jostc("raster/2-2.png") + " --matcher kort --skeleton-a " +
                            jostc("skeletons/2-0.json") + " --timing 0.75 -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(tween::read_skeleton(dir / "out" / "skeleton_b.json").joints.size(), 4u);
  const auto manifest = read_json(dir / "out" / "manifest.json");
  EXPECT_EQ(manifest["matcher"], "kort");
  EXPECT_EQ(manifest["path_model"], "skeletal");
  EXPECT_TRUE(manifest["skeletal"]["b_fitted"].get<bool>());
  std::set<int> strokes;
  for (const auto& run : manifest["skeletal"]["attachment"]) strokes.insert(run["stroke"].get<int>());
  EXPECT_GT(strokes.size(), 15u);  // of key A's 29
  const cv::Mat truth = read_image(jostc("raster/2-1.png"));
  EXPECT_LT(pipeline::animeinbet_chamfer(read_image(dir / "out" / "tween_01.png"), truth), 18.0);
}

TEST(TweenCli, BadSkeletonsAreOneLineNamingTheFileAndTheId) {
  const auto dir = test::scratch_dir("tween_skeleton_errors");
  const auto write = [&](const std::string& name, const std::string& json) {
    std::ofstream(dir / name) << json;
    return (dir / name).string();
  };
  const std::string joints = R"("joints": [{"id": "s", "x": 400, "y": 320}, {"id": "e", "x": 318, "y": 372}])";
  const std::string good = write("good.json", "{" + joints + R"(, "bones": [{"id": "upper", "joints": ["s", "e"]}]})");
  const std::string missing = write("missing.json", "{" + joints + R"(, "bones": [{"id": "upper", "joints": ["s", "wrist"]}]})");
  const std::string zero = write("zero.json", R"({"joints": [{"id": "s", "x": 4, "y": 3}, {"id": "e", "x": 4, "y": 3}],
                                                  "bones": [{"id": "upper", "joints": ["s", "e"]}]})");
  const std::string other = write("other.json", "{" + joints + R"(, "bones": [{"id": "humerus", "joints": ["s", "e"]}]})");
  const std::string path = write("path.json", "{" + joints + R"(, "bones": [{"id": "upper", "joints": ["s", "e"]}],
                                                             "paths": {"knee": [[0, 0], [5, 5]]}})");
  const std::string attach = write("attach.json", R"({"attach": {"0": "tail"}})");
  const std::string no_stroke = write("no_stroke.json", R"({"attach": {"100000": "upper"}})");
  const fs::path out = dir / "out";
  const auto tween = [&](const std::string& extra) {
    return "tween " + jostc("raster/2-0.png") + " " + jostc("raster/2-2.png") + " " + extra + " -o " + out.string();
  };
  test::expect_input_errors({{tween("--skeleton-a " + missing), "missing.json: bone \"upper\" names the missing joint \"wrist\""},
                             {tween("--skeleton-a " + zero), "zero.json: bone \"upper\" has length 0"},
                             {tween("--skeleton-a " + good + " --skeleton-b " + other), "other.json: bone \"humerus\""},
                             {tween("--skeleton-a " + path), "path.json: a path for the unknown joint \"knee\""},
                             {tween("--skeleton-a " + good + " --edits " + attach), "attach.json: attach: stroke 0 names the bone \"tail\""},
                             {tween("--skeleton-a " + good + " --edits " + no_stroke), "no_stroke.json: attach: key A has no stroke 100000"},
                             {tween("--skeleton-b " + good), "needs key A's"},
                             {tween("--skeleton-a " + good + " --paths linear"), "each choose how the strokes move"},
                             {tween("--skeleton-a " + good + " --matcher kort --paths coons"), "each choose how the strokes move"}},
                            out);
}

TEST(SkeletonCli, ProposeWritesASkeletonTweenReadsAndAPreview) {
  const auto dir = test::scratch_dir("skeleton_propose");
  const auto r = run_celkit("skeleton propose " + jostc("raster/2-0.png") + " -o " + (dir / "arm.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 bones"), std::string::npos) << r.output;
  EXPECT_EQ(read_image(dir / "arm.png").size(), cv::Size(480, 480));
  const auto t = run_celkit("tween " + jostc("raster/2-0.png") + " " + jostc("raster/2-2.png") + " --skeleton-a " +
                            (dir / "arm.json").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(t.exit_code, 0) << t.output;
  write_image(dir / "blank.png", cv::Mat(64, 64, CV_8U, cv::Scalar(255)));
  test::expect_input_errors({{"skeleton propose " + (dir / "blank.png").string() + " -o " + (dir / "x.json").string(), "blank.png"},
                             {"skeleton propose " + jostc("raster/2-0.png") + " -o " + (dir / "x.txt").string(), "x.txt"}},
                            dir / "x.json");
}

}  // namespace
}  // namespace celkit
