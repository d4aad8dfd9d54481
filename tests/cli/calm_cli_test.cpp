// `celkit calm` and `celkit eval calm` end to end on the kid's boiling line art, and their
// answers to bad input.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/stroke_graph.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::run_celkit;

// The first `count` sketchy frames, as arguments.
std::string sketchy_frames(int count) {
  std::string out;
  for (int i = 0; i < count; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", i);
    out += " " + (test::data_dir() / "kid/sketchy/frames" / name).string();
  }
  return out;
}

TEST(CalmCli, WritesEveryFrameAtEveryReductionWithOnionSheetPreviewAndManifest) {
  const auto dir = test::scratch_dir("calm");
  // A pin where the registration needs none: the run takes it and stays as good.
  std::ofstream(dir / "edits.json") << R"({"pins": [{"from_frame": "frame_0000", "to_frame": "frame_0004",
                                            "from": [300, 400], "to": [300.5, 400]}]})";
  const auto r = run_celkit("calm" + sketchy_frames(8) + " --reductions 0,1 --window 4 --edits " +
                            (dir / "edits.json").string() + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"reduction_000/frame_0000.json", "reduction_100/frame_0005.svg", "reduction_100/frame_0007.png",
                        "onion.png", "preview.gif", "manifest.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  const StrokeGraph g = read_stroke_graph(dir / "out/reduction_100/frame_0002.json");  // validates
  EXPECT_GT(g.strokes.size(), 300u);
  EXPECT_EQ(read_image(dir / "out/reduction_100/frame_0002.png").size(), cv::Size(576, 1008));
  EXPECT_EQ(read_image(dir / "out/onion.png").size(), cv::Size(3 * 576, 1008));  // input, 0 %, 100 %
  const auto manifest = read_json(dir / "out/manifest.json");
  EXPECT_EQ(manifest["representative_frames"], (std::vector<int>{0, 4, 7}));
  EXPECT_EQ(manifest["centring_radius"], 7);
  EXPECT_EQ(manifest["outputs"].size(), 2u * 8u * 3u + 2u);
}

TEST(CalmCli, EvalScoresCelkitAndBothBaselinesInOneRun) {
  const auto dir = test::scratch_dir("calm_eval");
  fs::create_directories(dir / "frames");
  for (int i = 0; i < 8; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", i);
    fs::copy_file(test::data_dir() / "kid/sketchy/frames" / name, dir / "frames" / name);
  }
  const auto r = run_celkit("eval calm --frames " + (dir / "frames").string() + " --truth " +
                            (test::data_dir() / "kid/sketchy/truth").string() + " --window 7 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_EQ(doc["frames"], 8);
  ASSERT_EQ(doc["methods"].size(), 1u + 5u + 2u);  // the input, five reductions, two baselines
  EXPECT_EQ(doc["methods"][1]["reduction"], 0.0);
  EXPECT_LT(doc["methods"][5]["noise"].get<double>(), doc["methods"][1]["noise"].get<double>());
}

TEST(CalmCli, BadInputIsOneLineAndWritesNothing) {
  const auto dir = test::scratch_dir("calm_errors");
  write_image(dir / "small.png", cv::Mat(100, 80, CV_8U, cv::Scalar(255)));
  const fs::path out = dir / "out";
  const std::string frames = sketchy_frames(4), o = " -o " + out.string();
  std::ofstream(dir / "not_consecutive.json") << R"({"pins": [{"from_frame": "frame_0000", "to_frame": "frame_0002",
                                                    "from": [10, 10], "to": [12, 10]}]})";
  std::ofstream(dir / "unknown.json") << R"({"pins": [{"from_frame": "frame_0000", "to_frame": "frame_0042",
                                            "from": [10, 10], "to": [12, 10]}]})";
  std::ofstream(dir / "bad_point.json") << R"({"pins": [{"from_frame": "frame_0000", "to_frame": "frame_0003",
                                              "from": [10], "to": [12, 10]}]})";
  test::expect_input_errors({{"calm" + frames + " --window 3 --edits " + (dir / "not_consecutive.json").string() + o,
                              "not consecutive representative frames"},
                             {"calm" + frames + " --window 3 --edits " + (dir / "unknown.json").string() + o, "frame_0042"},
                             {"calm" + frames + " --window 3 --edits " + (dir / "bad_point.json").string() + o, "bad_point.json"},
                             {"calm" + frames + " " + (dir / "small.png").string() + o, "small.png"},
                             {"calm" + frames + " --window 6" + o, "window"},
                             {"calm" + frames + " --keys frame_0009" + o, "frame_0009"},
                             {"calm" + frames + " --reduction 1.5" + o, "--reduction"},
                             {"calm" + frames + " --centring -1" + o, "--centring"},
                             {"calm " + (dir / "missing.png").string() + frames + o, "missing.png"}},
                            out);
}

}  // namespace
}  // namespace celkit
