// Every folder-writing command killed with SIGKILL part-way leaves, under the final names, only
// complete files (the earlier run's or this one's), and a rerun succeeds and leaves no temporary
// behind. Each command runs once to learn how long it takes; it is then killed at 10, 40, 70 and
// 95 % of that time, into the same folder, each kill checked (the first always kills: the
// program is still starting). The library build has its own, frame-exact kill test
// (resume_test.cpp).
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/svg_polylines.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

using test::kid;

// Runs celkit with `arguments` (split on spaces), SIGKILLed after `after` unless it ends first.
// Returns the exit code, or -1 if it was killed.
int run_and_kill(const std::string& arguments, std::chrono::milliseconds after) {
  std::vector<std::string> words{CELKIT_BINARY};
  for (std::size_t at = 0, next; at < arguments.size(); at = next + 1) {
    next = arguments.find(' ', at);
    if (next == std::string::npos) next = arguments.size();
    if (next > at) words.push_back(arguments.substr(at, next - at));
  }
  // Everything the child needs is made before the fork: between fork and exec it may call only
  // async-signal-safe functions (this process has threads, whose locks the child inherits).
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(null, STDOUT_FILENO), ::dup2(null, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(null);
  int status = 0;
  const auto end = std::chrono::steady_clock::now() + after;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() >= end) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every visible file of the folder reads whole; returns how many there are.
int expect_complete_files(const fs::path& out) {
  int files = 0;
  if (!fs::exists(out)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name.front() == '.') continue;
    ++files;
    const std::string ext = e.path().extension().string();
    try {
      if (ext == ".json") read_json(e.path());
      else if (ext == ".png" || ext == ".gif") read_image(e.path());
      else if (ext == ".svg") read_svg_polylines(e.path());
    } catch (const InputError& x) {
      ADD_FAILURE() << "a half-written file under its final name: " << x.what();
    }
  }
  return files;
}

void expect_no_temporaries(const fs::path& out) {
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".celkit-tmp-"), std::string::npos) << e.path();
}

// Runs `arguments` to the end once to time it, then kills it at shares of that time, checking the
// files of `out` after each kill, and last reruns it to the end. With `fresh`, the folder is
// removed after the timed run, so the first kill meets an empty one.
void kill_at_several_points(const std::string& name, const std::string& arguments, const fs::path& out, bool fresh) {
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run_and_kill(arguments, std::chrono::minutes(5)), 0) << name;
  const auto took = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
  if (fresh) fs::remove_all(out);
  int killed = 0;
  for (double share : {0.1, 0.4, 0.7, 0.95}) {
    const auto after = std::chrono::milliseconds(static_cast<long>(share * took.count()));
    killed += run_and_kill(arguments, after) == -1;
    SCOPED_TRACE(name + " killed at " + std::to_string(after.count()) + " ms");
    expect_complete_files(out);
  }
  EXPECT_GT(killed, 0) << name << ": never killed, every run ended before its kill";
  ASSERT_EQ(run_and_kill(arguments, std::chrono::minutes(5)), 0) << name << ": the rerun failed";
  EXPECT_GT(expect_complete_files(out), 0);
  expect_no_temporaries(out);
}

// A job that writes the folder given by -o, killed from an empty folder.
void kill_at_several_points(const std::string& name, const std::string& arguments_without_output) {
  const fs::path out = test::scratch_dir("kill_" + name) / "out";
  kill_at_several_points(name, arguments_without_output + " -o " + out.string(), out, true);
}

TEST(KilledJobs, VectorizeLeavesCompleteFilesAndRerunsCleanly) {
  kill_at_several_points("vectorize", "vectorize " + kid("lineart/frame_0000.png") + " " + kid("lineart/frame_0030.png") +
                                          " " + kid("lineart/frame_0060.png"));
}

TEST(KilledJobs, TweenLeavesCompleteFilesAndRerunsCleanly) {
  kill_at_several_points("tween", "tween " + kid("lineart/frame_0000.png") + " " + kid("lineart/frame_0060.png") +
                                      " --timing even:5");
}

TEST(KilledJobs, ContourLeavesCompleteFilesAndRerunsCleanly) {
  kill_at_several_points("contour", "contour " + kid("rgba/frame_0000.png") + " " + kid("rgba/frame_0060.png") +
                                        " --layers-a " + kid("layers/frame_0000.png") + " --layers-b " +
                                        kid("layers/frame_0060.png") + " --layer-names " + kid("layers/layers.json") +
                                        " --timing 0.25,0.5,0.75");
}

TEST(KilledJobs, InbetweenLeavesCompleteFilesAndRerunsCleanly) {
  kill_at_several_points("inbetween", "inbetween " + kid("rgba/frame_0000.png") + " " + kid("rgba/frame_0060.png") +
                                          " --layers-a " + kid("layers/frame_0000.png") + " --layers-b " +
                                          kid("layers/frame_0060.png") + " --layer-names " + kid("layers/layers.json") +
                                          " --timing 0.5");
}

TEST(KilledJobs, CalmLeavesCompleteFilesAndRerunsCleanly) {
  // Three frames at two reductions write every kind of file calm writes, in a quarter of the
  // time eight frames took.
  std::string frames;
  for (int i = 0; i < 3; ++i) frames += " " + kid("sketchy/frames/frame_000" + std::to_string(i) + ".png");
  kill_at_several_points("calm", "calm" + frames + " --window 1 --reductions 0.5,1");
}

TEST(KilledJobs, ResequenceLeavesCompleteFilesAndRerunsCleanly) {
  const fs::path library = test::kid_truth_library(test::scratch_dir("kill_library"), 10);
  kill_at_several_points("resequence", "resequence " + library.string() +
                                           " --from frame_0000 --to frame_0060 --frames 8 --max-jump 3");
}

TEST(KilledJobs, LibraryMergeLeavesCompleteFilesAndRerunsCleanly) {
  const fs::path dir = test::scratch_dir("kill_merge"), model = dir / "model.json", lib = dir / "lib";
  ASSERT_EQ(test::run_celkit("segment train --frame " + kid("scanned/frames/frame_0000.jpg") + " --labels " +
                             kid("scanned/scribbles/frame_0000.png") + " --max-samples 100 -o " + model.string())
                .exit_code,
            0);
  for (const char* shard : {"0/2", "1/2"})
    ASSERT_EQ(test::run_celkit("library build --model " + model.string() + " -o " + lib.string() + " --shard " + shard +
                               " " + kid("scanned/frames"))
                  .exit_code,
              0);
  kill_at_several_points("library merge", "library merge " + lib.string(), lib, false);
}

}  // namespace
}  // namespace celkit
