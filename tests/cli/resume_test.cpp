// A library build killed with SIGKILL part-way and run again gives the same outputs as one
// uninterrupted build, and leaves no temporary file behind.
#include <celkit/core/frame_sequence.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>

#include <chrono>
#include <csignal>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

extern char** environ;

namespace celkit {
namespace fs = std::filesystem;
namespace {

std::size_t frames_in_manifest(const fs::path& outdir) {
  try {
    return read_json(outdir / "manifest.json").at("frames").size();
  } catch (...) {
    return 0;
  }
}

bool same_pixels(const fs::path& a, const fs::path& b) {
  const cv::Mat x = read_image(a), y = read_image(b);
  return x.size() == y.size() && x.type() == y.type() && cv::norm(x, y, cv::NORM_INF) == 0;
}

TEST(LibraryResume, KilledAndResumedBuildEqualsACleanBuild) {
  const auto dir = test::scratch_dir("resume");
  const auto kid = test::data_dir() / "kid" / "scanned";
  const std::string model = (dir / "m.json").string();
  ASSERT_EQ(test::run_celkit("segment train --frame " + (kid / "frames/frame_0000.jpg").string() + " --labels " +
                             (kid / "scribbles/frame_0000.png").string() + " --max-samples 100 -o " + model)
                .exit_code,
            0);
  const std::string frames = (kid / "frames").string();
  ASSERT_EQ(test::run_celkit("library build --model " + model + " -o " + (dir / "clean").string() + " " + frames).exit_code, 0);

  // Start a one-job build, kill it once a few frames are recorded.
  const fs::path killed = dir / "killed";
  std::vector<std::string> args{CELKIT_BINARY, "library", "build", "--model", model, "-o", killed.string(), "-j", "1", frames};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, CELKIT_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (frames_in_manifest(killed) < 5 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::size_t before = frames_in_manifest(killed);
  ASSERT_GE(before, 5u);
  ASSERT_LT(before, 61u) << "the build finished before it could be killed";

  const auto resumed = test::run_celkit("library build --model " + model + " -o " + killed.string() + " " + frames);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(std::to_string(before) + " already done"), std::string::npos) << resumed.output;
  EXPECT_EQ(frames_in_manifest(killed), 61u);
  for (const fs::path& frame : list_frames(frames)) {
    const std::string stem = frame.stem().string();
    EXPECT_TRUE(same_pixels(dir / "clean" / "masks" / (stem + ".png"), killed / "masks" / (stem + ".png"))) << stem;
    EXPECT_TRUE(same_pixels(dir / "clean" / "cutouts" / (stem + ".png"), killed / "cutouts" / (stem + ".png"))) << stem;
  }
  for (const auto& entry : fs::recursive_directory_iterator(killed))
    EXPECT_EQ(entry.path().filename().string().find(".celkit-tmp-"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace celkit
