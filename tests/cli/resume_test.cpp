// A library build killed with SIGKILL part-way and run again gives the same outputs as one
// uninterrupted build, redoes none of the frames it had recorded, and leaves no temporary file
// behind. The kill is deterministic: the killed build (a child process) writes its manifest
// after every frame and kills itself when the k-th frame is reported, so exactly k frames are
// recorded.
#include <csignal>
#include <map>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/core/frame_sequence.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/pipeline/build_library.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kRecordedBeforeKill = 7;

bool same_pixels(const fs::path& a, const fs::path& b) {
  const cv::Mat x = read_image(a), y = read_image(b);
  return x.size() == y.size() && x.type() == y.type() && cv::norm(x, y, cv::NORM_INF) == 0;
}

// A one-job build in a child process that kills itself once `k` frames are recorded.
void build_and_kill_after(const fs::path& model, const fs::path& frames, const fs::path& output, std::size_t k) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    pipeline::LibraryBuildOptions o;
    o.model = model, o.output = output, o.frames = list_frames(frames), o.jobs = 1;
    o.manifest_interval = std::chrono::milliseconds(0);
    o.progress.report = [k](std::size_t done, std::size_t) {
      if (done == k) ::raise(SIGKILL);
    };
    pipeline::build_library(o);
    ::_exit(0);  // not reached: the build has more than k frames
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the build was not killed";
}

// Each recorded frame's record, by input path.
std::map<std::string, nlohmann::json> records(const fs::path& library) {
  const nlohmann::json manifest = read_json(library / "manifest.json");
  std::map<std::string, nlohmann::json> out;
  for (const auto& r : manifest.at("frames")) out[r.at("input").get<std::string>()] = r;
  return out;
}

TEST(LibraryResume, KilledAndResumedBuildEqualsACleanBuild) {
  const auto dir = test::scratch_dir("resume");
  const auto kid = test::data_dir() / "kid" / "scanned";
  const fs::path model = dir / "m.json", frames = kid / "frames";
  ASSERT_EQ(test::run_celkit("segment train --frame " + (kid / "frames/frame_0000.jpg").string() + " --labels " +
                             (kid / "scribbles/frame_0000.png").string() + " --max-samples 100 -o " + model.string())
                .exit_code,
            0);
  ASSERT_EQ(test::run_celkit("library build --model " + model.string() + " -o " + (dir / "clean").string() + " " +
                             frames.string())
                .exit_code,
            0);

  const fs::path killed = dir / "killed";
  build_and_kill_after(model, frames, killed, kRecordedBeforeKill);
  const auto before = records(killed);
  ASSERT_EQ(before.size(), kRecordedBeforeKill);
  std::map<std::string, fs::file_time_type> written;
  for (const auto& [input, r] : before) written[input] = fs::last_write_time(killed / r.at("mask").get<std::string>());

  const auto resumed = test::run_celkit("library build --model " + model.string() + " -o " + killed.string() + " " +
                                        frames.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const auto after = records(killed);
  EXPECT_EQ(after.size(), 61u);
  for (const auto& [input, r] : before) {  // recorded frames were kept, not redone
    EXPECT_EQ(after.at(input), r) << input;
    EXPECT_EQ(fs::last_write_time(killed / r.at("mask").get<std::string>()), written.at(input)) << input;
  }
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
