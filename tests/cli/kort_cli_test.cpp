// `celkit tween --matcher kort` and `celkit eval match` end to end, and their answers to bad input.
#include <algorithm>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/stroke_graph.h>
#include <celkit/pipeline/evaluate_tween.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::run_celkit;

using test::kid;
std::string keys() { return kid("lineart/frame_0000.png") + " " + kid("lineart/frame_0060.png"); }

TEST(KortCli, TweenWritesCoonsInbetweensAndTheChainMatches) {
  const auto dir = test::scratch_dir("kort_tween");
  const auto r = run_celkit("tween " + keys() + " --matcher kort --timing 0.5 -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("by their chains"), std::string::npos) << r.output;
  read_stroke_graph(dir / "out" / "tween_01.json");  // validates
  const cv::Mat png = read_image(dir / "out" / "tween_01.png");
  // Drawn with the scans' ink: measured 0.81 (its strokes drawn 1.06; BetweenIT's spirals 0.70
  // with the ink, 0.95 drawn; the nearest key 1.79).
  EXPECT_LT(pipeline::animeinbet_chamfer(png, read_image(kid("lineart/frame_0030.png"))), 0.86);
  const auto manifest = read_json(dir / "out" / "manifest.json");
  const auto& outputs = manifest["outputs"];
  const auto record = std::find_if(outputs.begin(), outputs.end(), [](const auto& o) { return o["path"] == "tween_01.png"; });
  ASSERT_NE(record, outputs.end());
  EXPECT_EQ((*record)["drawn_with"], "scans' ink");
  EXPECT_EQ(manifest["matcher"], "kort");
  EXPECT_EQ(manifest["path_model"], "coons");
  const auto& k = manifest["kort"];
  EXPECT_GT(k["chain_matches"].size(), 190u);  // measured 234, over all rounds, of 214 chains
  // The kid is redrawn in place: its lines move less than the 1 % floor of the unit.
  EXPECT_EQ(k["translation_unit_from"], "shot");
  EXPECT_DOUBLE_EQ(k["translation_unit"].get<double>(), 0.01);
  EXPECT_LT(k["assignment"]["residual_motion_px"].get<double>(), 6.0);  // measured 4.0
  EXPECT_EQ(k["chains_a"].size(), 214u);
  EXPECT_EQ(k["unassigned"], "hold");
  EXPECT_EQ(k["rules"].size(), 8u);
  for (const auto& m : k["chain_matches"]) ASSERT_GE(m["paths"].size(), 2u);
  EXPECT_LE(k["assignment"]["hungarian_cost"].get<double>(), k["assignment"]["metropolis_cost"].get<double>() + 1e-9);
  EXPECT_TRUE(fs::exists(dir / "out" / "onion.png"));

  // The same seed, the same inbetween; fade draws the unassigned chains thinner at t = 1/2.
  const auto again = run_celkit("tween " + keys() + " --matcher kort --timing 0.5 -o " + (dir / "again").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(read_json(dir / "again" / "tween_01.json"), read_json(dir / "out" / "tween_01.json"));
  const auto fade = run_celkit("tween " + keys() + " --matcher kort --unassigned fade --paths linear --timing 0.5 -o " +
                               (dir / "fade").string());
  ASSERT_EQ(fade.exit_code, 0) << fade.output;
  const auto fm = read_json(dir / "fade" / "manifest.json");
  EXPECT_EQ(fm["path_model"], "linear");
  EXPECT_EQ(fm["kort"]["unassigned"], "fade");
}

TEST(KortCli, TheTranslationUnitFollowsTheShotsMotion) {
  // The jostc car squashes and jumps about 100 px: 95 % of its ink lies within 47 px of the
  // other key's after the drawings' frames, so the unit is 1.5 times that, 7.9 % of the
  // diagonal (measured). At the old fixed 5 %, 14 of its 25 chains found partners and the
  // inbetween measured 72.12; at the shot's own, 22 and 51.57 (BetweenIT + linear: 59.83).
  const auto dir = test::scratch_dir("kort_unit");
  const std::string keys = (test::data_dir() / "jostc/clean/raster/4-0.png").string() + " " +
                           (test::data_dir() / "jostc/clean/raster/4-2.png").string();
  const auto shot = run_celkit("tween " + keys + " --matcher kort --timing 0.5 -o " + (dir / "shot").string());
  const auto fixed = run_celkit("tween " + keys + " --matcher kort --translation-unit 0.05 --timing 0.5 -o " + (dir / "fixed").string());
  ASSERT_EQ(shot.exit_code, 0) << shot.output;
  ASSERT_EQ(fixed.exit_code, 0) << fixed.output;
  const auto s = read_json(dir / "shot" / "manifest.json"), f = read_json(dir / "fixed" / "manifest.json");
  EXPECT_EQ(f["kort"]["translation_unit_from"], "user");
  EXPECT_DOUBLE_EQ(f["kort"]["translation_unit"].get<double>(), 0.05);
  EXPECT_EQ(s["kort"]["translation_unit_from"], "shot");
  EXPECT_NEAR(s["kort"]["translation_unit"].get<double>(), 0.0785, 0.01);
  EXPECT_NEAR(s["kort"]["assignment"]["residual_motion_px"].get<double>(), 47.4, 5);
  EXPECT_GT(s["kort"]["chain_matches"].size(), f["kort"]["chain_matches"].size() + 4);
  const cv::Mat truth = read_image(test::data_dir() / "jostc/clean/raster/4-1.png");
  EXPECT_LT(pipeline::animeinbet_chamfer(read_image(dir / "shot" / "tween_01.png"), truth),
            pipeline::animeinbet_chamfer(read_image(dir / "fixed" / "tween_01.png"), truth));
}

TEST(KortCli, BadMatcherOptionsAndEditsAreOneLine) {
  const auto dir = test::scratch_dir("kort_errors");
  std::ofstream(dir / "rule.json") << R"({"rules_off": ["gravity"]})";
  std::ofstream(dir / "group.json") << R"({"groups": {"a": [[0, 999]]}})";
  std::ofstream(dir / "path.json") << R"({"paths": [[[10, 10]]]})";
  std::ofstream(dir / "remove.json") << R"({"remove_paths": [[5000, 5000]]})";
  std::ofstream(dir / "kind.json") << R"({"groups": "all"})";
  std::ofstream(dir / "skeleton.json") << R"({"joints": [], "bones": []})";
  {
    std::ofstream many(dir / "many.svg");  // 2,000 separate marks: beyond kMaxKortChains
    many << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 500 500">)";
    for (int i = 0; i < 2000; ++i)
      many << "<path d=\"M" << (i % 50) * 10 + 1 << " " << (i / 50) * 10 + 1 << " l4 4\"/>";
    many << "</svg>";
  }
  const fs::path out = dir / "out";
  const auto tween = [&](const std::string& extra) { return "tween " + keys() + " --matcher kort " + extra + " -o " + out.string(); };
  const auto edits = [&](const char* name) { return tween("--edits " + (dir / name).string()); };
  test::expect_input_errors({{tween("--paths spiral"), "--paths spiral"},
                             {tween("--translation-unit 5"), "--translation-unit"},
                             {"tween " + keys() + " --paths coons -o " + out.string(), "--paths coons"},
                             {edits("rule.json"), "gravity"},
                             {edits("group.json"), "no chain 999"},
                             {edits("path.json"), "at least 2 points"},
                             {edits("remove.json"), "no animation path"},
                             {edits("kind.json"), "kind.json"},
                             {tween("--skeleton-a " + (dir / "skeleton.json").string()), "skeleton.json"},
                             {"tween " + (dir / "many.svg").string() + " " + (dir / "many.svg").string() + " --matcher kort -o " +
                                  out.string(),
                              "many.svg"}},
                            out);
}

TEST(KortCli, EvalMatchScoresBothMatchersAgainstTheStrokeLabels) {
  const auto r = run_celkit("eval match " + keys() + " --labels-a " + kid("stroke_labels/frame_0000.png") + " --labels-b " +
                            kid("stroke_labels/frame_0060.png") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output);
  ASSERT_EQ(doc["matchers"].size(), 3u);
  EXPECT_EQ(doc["matchers"][0]["matcher"], "kort");
  EXPECT_EQ(doc["matchers"][1]["matcher"], "cta (proximity)");
  EXPECT_EQ(doc["strokes_a"].get<int>(), 399);
  for (const auto& m : doc["matchers"]) {
    EXPECT_EQ(m["labelled"].get<int>(), 399);
    EXPECT_LE(m["right"].get<int>(), m["matched"].get<int>());
  }
  EXPECT_TRUE(doc["kort_assignment"].contains("hungarian_cost"));

  const auto dir = test::scratch_dir("eval_match_errors");
  write_image(dir / "small.png", cv::Mat(10, 10, CV_8U, cv::Scalar(0)));
  test::expect_input_errors({{"eval match " + keys() + " --labels-a " + (dir / "small.png").string() + " --labels-b " +
                                  kid("stroke_labels/frame_0060.png"),
                              "small.png"}},
                            dir / "out");
}

}  // namespace
}  // namespace celkit
