// `celkit demo` end to end: every stage runs on data/, what it lists exists, the library it builds
// scores as the segmentation tests say, and demo data that is not there is a clear error.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <celkit/core/json_io.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::run_celkit;

TEST(DemoCli, RunsEveryStageAndListsWhatItWrote) {
  const auto dir = test::scratch_dir("demo");
  const auto r = run_celkit("demo -j 2 -o " + (dir / "out").string() + " --data " + test::data_dir().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int stage = 1; stage <= 9; ++stage)
    EXPECT_NE(r.output.find("[" + std::to_string(stage) + "/9]"), std::string::npos) << "stage " << stage;
  const auto manifest = read_json(dir / "out" / "manifest.json");
  EXPECT_EQ(manifest["format"], "celkit-demo");
  ASSERT_EQ(manifest["outputs"].size(), 18u);
  for (const auto& o : manifest["outputs"]) EXPECT_TRUE(fs::exists(dir / "out" / o["path"].get<std::string>())) << o;
  // The kid library as tests/segment/kid_segmentation_test.cpp measures it: mean IoU 0.981.
  const auto scores = read_json(dir / "out" / "kid_eval.json");
  EXPECT_EQ(scores["count"].get<int>(), 61);
  EXPECT_GT(scores["mean_iou"].get<double>(), 0.975);
  EXPECT_TRUE(scores["below_threshold"].empty());
  // The re-sequenced clip keeps every step within its 3 px and fills a jump.
  const auto sequence = read_json(dir / "out" / "kid_resequence" / "sequence.json");
  for (const auto& f : sequence["frames"]) EXPECT_LE(f["jump_px"].get<double>(), 3.0) << f;
  bool filled = false;
  for (const auto& s : sequence["filled_steps"]) filled |= s["above_threshold"] && s["filled"];
  EXPECT_TRUE(filled);
}

TEST(DemoCli, MissingDemoDataIsAnInputError) {
  const auto dir = test::scratch_dir("demo_missing");
  const auto r = run_celkit("demo -o " + (dir / "out").string() + " --data " + (dir / "no-data").string());
  test::expect_input_error(r, "no-data", dir / "out" / "manifest.json");
}

}  // namespace
}  // namespace celkit
