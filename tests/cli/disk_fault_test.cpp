// Every folder-writing job under faults. Writing into a full filesystem or a read-only one: one
// line naming the file and the fault, exit 2, no partial file, and the earlier outputs as they
// were. Each of those tests mounts its own small tmpfs and removes it, which needs root (the
// README's test command runs as root); without it the test fails saying so. And a second run into
// a folder that a run holds: refused at once, naming the holder, writing nothing; once the holder
// is killed, the next run writes.
#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <vector>
#include <csignal>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <opencv2/imgproc.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/output_lock.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

// A tmpfs of `kilobytes` at a fresh folder, unmounted at the end.
class Tmpfs {
 public:
  explicit Tmpfs(const std::string& name, int kilobytes) : dir_(test::scratch_dir(name) / "mnt") {
    fs::create_directories(dir_);
    const std::string options = "size=" + std::to_string(kilobytes) + "k";
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~Tmpfs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  bool read_only() { return ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0; }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

// A folder-writing job: its command line into `out`, a small run and a larger one.
struct Job {
  std::string name;
  int disk_kilobytes;
  std::string (*into)(const fs::path& out, bool larger);
};

std::string tween_into(const fs::path& out, bool larger) {
  const std::string kid = (test::data_dir() / "kid/lineart").string();
  return "tween " + kid + "/frame_0000.png " + kid + "/frame_0060.png --timing " + (larger ? "0.25,0.5,0.75" : "0.5") +
         " -o " + out.string();
}

// The kid's first three sketchy frames at half size, made once: the faults do not depend on the
// frames' size, and calm on them takes a quarter of the time (most of all under the sanitizers).
const std::string& half_size_sketchy_frames() {
  static const std::string frames = [] {
    const fs::path dir = test::scratch_dir("calm_half_size");
    std::string list;
    for (int i = 0; i < 3; ++i) {
      const std::string name = "frame_000" + std::to_string(i) + ".png";
      cv::Mat half;
      cv::resize(read_image(test::data_dir() / "kid/sketchy/frames" / name), half, {}, 0.5, 0.5, cv::INTER_AREA);
      write_image(dir / name, half);
      list += " " + (dir / name).string();
    }
    return list;
  }();
  return frames;
}

std::string calm_into(const fs::path& out, bool larger) {
  return "calm" + half_size_sketchy_frames() + " --window 1 --reductions " + (larger ? "0.5,1" : "1") + " -o " +
         out.string();
}

// A library of the kid's frames 0, 30 and 60, made once (test_support.h).
const fs::path& three_frame_library() {
  static const fs::path library = test::kid_truth_library(test::scratch_dir("resequence_library"), 30);
  return library;
}

std::string resequence_into(const fs::path& out, bool larger) {
  return "resequence " + three_frame_library().string() + " --from frame_0000 --to frame_0060 --fill none --frames " +
         (larger ? "4" : "3") + " -o " + out.string();
}

using test::kid;

// A colour model of the kid's scans, trained once.
const fs::path& kid_model() {
  static const fs::path model = [] {
    const fs::path path = test::scratch_dir("disk_model") / "model.json";
    const auto trained = test::run_celkit("segment train --frame " + kid("scanned/frames/frame_0000.jpg") + " --labels " +
                                          kid("scanned/scribbles/frame_0000.png") + " --max-samples 100 -o " + path.string());
    EXPECT_EQ(trained.exit_code, 0) << trained.output;
    return path;
  }();
  return model;
}

std::string library_into(const fs::path& out, bool larger) {
  std::string frames;
  for (const char* n : {"0000", "0001", "0002"})
    if (larger || std::string(n) != "0002") frames += " " + kid("scanned/frames/frame_" + std::string(n) + ".jpg");
  return "library build --model " + kid_model().string() + " -o " + out.string() + frames;
}

std::string vectorize_into(const fs::path& out, bool larger) {
  return "vectorize " + kid("lineart/frame_0000.png") + " " + kid("lineart/frame_0030.png") +
         (larger ? " " + kid("lineart/frame_0060.png") : "") + " -o " + out.string();
}

std::string layers(const std::string& job, const fs::path& out, bool larger) {
  return job + " " + kid("rgba/frame_0000.png") + " " + kid("rgba/frame_0060.png") + " --layers-a " +
         kid("layers/frame_0000.png") + " --layers-b " + kid("layers/frame_0060.png") + " --layer-names " +
         kid("layers/layers.json") + " --timing " + (larger ? "0.25,0.5" : "0.5") + " -o " + out.string();
}
std::string contour_into(const fs::path& out, bool larger) { return layers("contour", out, larger); }
std::string inbetween_into(const fs::path& out, bool larger) { return layers("inbetween", out, larger); }

const Job kJobs[] = {{"tween", 2048, tween_into},         {"calm", 8192, calm_into},
                     {"resequence", 8192, resequence_into}, {"library", 4096, library_into},
                     {"vectorize", 2048, vectorize_into},   {"contour", 4096, contour_into},
                     {"inbetween", 8192, inbetween_into}};

// Every file under `dir` with its bytes, but the run lock (which holds the last run's pid).
std::map<fs::path, std::string> contents(const fs::path& dir) {
  std::map<fs::path, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == ".celkit.lock") continue;
    std::ifstream in(e.path(), std::ios::binary);
    out[e.path()] = std::string(std::istreambuf_iterator<char>(in), {});
  }
  return out;
}

// A first run into `out` on the mounted disk; returns its files.
std::map<fs::path, std::string> earlier_outputs(const Tmpfs& disk, const Job& job, const fs::path& out) {
  EXPECT_TRUE(disk.mounted()) << "cannot mount a tmpfs at " << disk.dir() << ": the test needs root";
  EXPECT_EQ(test::run_celkit(job.into(out, false)).exit_code, 0) << job.name;
  return fs::exists(out) ? contents(out) : std::map<fs::path, std::string>{};
}

// The files of `after` that are not as in `before`, named (a byte diff of images helps no one).
void expect_same_files(const std::map<fs::path, std::string>& before, const std::map<fs::path, std::string>& after) {
  for (const auto& [path, bytes] : before) {
    const auto it = after.find(path);
    EXPECT_TRUE(it != after.end()) << path << " is gone";
    if (it != after.end()) EXPECT_TRUE(it->second == bytes) << path << " changed";
  }
  for (const auto& [path, bytes] : after) EXPECT_TRUE(before.count(path)) << path << " is new";
}

void expect_one_line_error(const test::CommandResult& r, const std::string& fault) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("celkit: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(fault), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

// Each job on its own small disk, with the earlier run's outputs on it.
class DiskFaults : public ::testing::TestWithParam<Job> {
 protected:
  void SetUp() override {
    disk_ = std::make_unique<Tmpfs>(std::string(test_info()->name()).substr(0, 9) + "_" + GetParam().name,
                                    GetParam().disk_kilobytes);
    out_ = disk_->dir() / "out";
    before_ = earlier_outputs(*disk_, GetParam(), out_);
    ASSERT_FALSE(before_.empty());
  }
  const ::testing::TestInfo* test_info() const { return ::testing::UnitTest::GetInstance()->current_test_info(); }

  std::unique_ptr<Tmpfs> disk_;
  fs::path out_;
  std::map<fs::path, std::string> before_;
};

TEST_P(DiskFaults, AFullDiskFailsInOneLineAndKeepsTheEarlierOutputs) {
  // Fill the disk but for 8 KB, less than any one output file.
  {
    std::ofstream filler(disk_->dir() / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (filler.write(block.data(), block.size())) {
    }
  }
  fs::resize_file(disk_->dir() / "filler", fs::file_size(disk_->dir() / "filler") - 8192);
  expect_one_line_error(test::run_celkit(GetParam().into(out_, true)), out_.string());
  expect_same_files(before_, contents(out_));  // no partial file, no temporary, the earlier run's files intact
}

TEST_P(DiskFaults, AReadOnlyFolderFailsInOneLineAndKeepsTheEarlierOutputs) {
  ASSERT_TRUE(disk_->read_only());
  expect_one_line_error(test::run_celkit(GetParam().into(out_, false)), "Read-only file system");
  expect_same_files(before_, contents(out_));
  // A new folder on it cannot even be made.
  const fs::path fresh = disk_->dir() / "fresh";
  expect_one_line_error(test::run_celkit(GetParam().into(fresh, false)), fresh.string());
  EXPECT_FALSE(fs::exists(fresh));
}

INSTANTIATE_TEST_SUITE_P(FolderJobs, DiskFaults, ::testing::ValuesIn(kJobs),
                         [](const ::testing::TestParamInfo<Job>& info) { return info.param.name; });

class TwoRuns : public ::testing::TestWithParam<Job> {};

TEST_P(TwoRuns, ASecondRunIntoAHeldFolderIsRefusedAndAKilledHolderLeavesNoStaleLock) {
  const fs::path out = test::scratch_dir("held_" + GetParam().name) / "out";
  // A child takes the folder's lock as a run does, says so through a pipe, and waits to be killed.
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t holder = ::fork();
  ASSERT_GE(holder, 0);
  if (holder == 0) {
    const OutputLock lock(out);
    const char ok = 1;
    if (::write(ready[1], &ok, 1) != 1) ::_exit(1);
    ::pause();
    ::_exit(0);
  }
  char ok = 0;
  ASSERT_EQ(::read(ready[0], &ok, 1), 1);
  expect_one_line_error(test::run_celkit(GetParam().into(out, false)),
                        "another celkit run (process " + std::to_string(holder) + ") is writing here");
  EXPECT_TRUE(contents(out).empty()) << GetParam().name << " wrote beside the holder";
  ::kill(holder, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(holder, &status, 0), holder);
  const auto after = test::run_celkit(GetParam().into(out, false));
  EXPECT_EQ(after.exit_code, 0) << after.output;
  EXPECT_FALSE(contents(out).empty());
}

// The jobs whose manifest lists every file of the run (a library's keeps every frame it has built).
std::vector<Job> listing_jobs() {
  std::vector<Job> out;
  for (const Job& j : kJobs)
    if (j.name != "library") out.push_back(j);
  return out;
}

class Reruns : public ::testing::TestWithParam<Job> {};

TEST_P(Reruns, ARerunOfFewerOutputsLeavesOnlyWhatItsManifestLists) {
  // A larger run, then a smaller one into the same folder: what the first wrote beyond the
  // second's outputs is gone, so the folder is what its manifest says.
  const fs::path out = test::scratch_dir("rerun_" + GetParam().name) / "out";
  ASSERT_EQ(test::run_celkit(GetParam().into(out, true)).exit_code, 0);
  const auto r = test::run_celkit(GetParam().into(out, false));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::set<fs::path> listed{out / "manifest.json"};
  const nlohmann::json manifest = read_json(out / "manifest.json");
  for (const auto& o : manifest["outputs"]) listed.insert(out / o["path"].get<std::string>());
  for (const auto& [path, bytes] : contents(out)) EXPECT_TRUE(listed.count(path)) << path << " is left from the larger run";
}

INSTANTIATE_TEST_SUITE_P(FolderJobs, Reruns, ::testing::ValuesIn(listing_jobs()),
                         [](const ::testing::TestParamInfo<Job>& info) { return info.param.name; });

INSTANTIATE_TEST_SUITE_P(FolderJobs, TwoRuns, ::testing::ValuesIn(kJobs),
                         [](const ::testing::TestParamInfo<Job>& info) { return info.param.name; });

}  // namespace
}  // namespace celkit
