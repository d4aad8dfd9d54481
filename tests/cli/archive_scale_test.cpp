// Archive scale from the CLI (README, "Archive scale"): a library built in shards, two of them at
// once, and merged is byte for byte the library one build makes; a killed shard resumes; bad
// shardings and merges are refused in one line with nothing written; and a real one-node Slurm
// cluster (scripts/slurm-cluster.sh) builds the same library through `library submit --slurm`.
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <celkit/core/frame_sequence.h>
#include <celkit/pipeline/build_library.h>

#include "support/test_support.h"

namespace celkit {
namespace fs = std::filesystem;
namespace {

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file an unsharded build writes (masks, cutouts, manifest, contact sheet) is in `other`
// with the same bytes.
void expect_same_library(const fs::path& single, const fs::path& other) {
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(single)) {
    if (!entry.is_regular_file() || entry.path().filename() == ".celkit.lock") continue;
    const fs::path relative = fs::relative(entry.path(), single);
    ++files;
    EXPECT_TRUE(bytes_of(entry.path()) == bytes_of(other / relative)) << relative;
  }
  EXPECT_GT(files, 2u);
}

class ArchiveScale : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::scratch_dir("archive"));
    const fs::path kid = test::data_dir() / "kid" / "scanned";
    const auto trained = test::run_celkit("segment train --frame " + (kid / "frames/frame_0000.jpg").string() +
                                          " --labels " + (kid / "scribbles/frame_0000.png").string() +
                                          " --max-samples 100 -o " + model().string());
    ASSERT_EQ(trained.exit_code, 0) << trained.output;
    const auto built = test::run_celkit("library build --model " + model().string() + " -o " + single().string() + " " + frames());
    ASSERT_EQ(built.exit_code, 0) << built.output;
  }
  static void TearDownTestSuite() { delete dir_; }

  static fs::path model() { return *dir_ / "model.json"; }
  static fs::path single() { return *dir_ / "single"; }
  static std::string frames() { return (test::data_dir() / "kid" / "scanned" / "frames").string(); }
  static std::string build(const fs::path& out) {
    return "library build --model " + model().string() + " -o " + out.string() + " " + frames();
  }

  static fs::path* dir_;
};
fs::path* ArchiveScale::dir_ = nullptr;

TEST_F(ArchiveScale, ShardsBuiltSideBySideAndMergedEqualOneBuild) {
  const fs::path out = test::scratch_dir("sharded") / "lib";
  // Shards 0 and 1 at once into one folder, then shard 2.
  const auto both = test::run_celkit(build(out) + " --shard 0/3 & '" CELKIT_BINARY "' " + build(out) +
                                     " --shard 1/3; s=$?; wait $!; exit $(( s | $? ))");
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_FALSE(fs::exists(out / "manifest.json"));  // the shards leave the manifest to the merge
  const auto last = test::run_celkit(build(out) + " --shard 2/3");
  ASSERT_EQ(last.exit_code, 0) << last.output;
  EXPECT_NE(last.output.find("21 frames: 21 built"), std::string::npos) << last.output;
  const auto merged = test::run_celkit("library merge " + out.string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_NE(merged.output.find("3 shards merged: 61 frames, 0 failed"), std::string::npos) << merged.output;
  expect_same_library(single(), out);
}

TEST_F(ArchiveScale, AKilledShardResumesAndItsMergeEqualsOneBuild) {
  const fs::path out = test::scratch_dir("killed") / "lib";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // shard 1/2 of the same frames, killed once 5 frames are recorded
    pipeline::LibraryBuildOptions o;
    o.model = model(), o.output = out, o.frames = list_frames(frames()), o.jobs = 1;
    o.shard = pipeline::Shard{1, 2};
    o.manifest_interval = std::chrono::milliseconds(0);
    o.progress.report = [](std::size_t done, std::size_t) {
      if (done == 5) ::raise(SIGKILL);
    };
    pipeline::build_library(o);
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the shard was not killed";
  const auto early = test::run_celkit("library merge " + out.string());
  test::expect_input_error(early, "shard 0/2 is missing", out / "manifest.json");
  ASSERT_EQ(test::run_celkit(build(out) + " --shard 0/2").exit_code, 0);
  const auto incomplete = test::run_celkit("library merge " + out.string());
  test::expect_input_error(incomplete, "shard 1/2 is not complete (5 of 31 frames)", out / "manifest.json");
  const auto resumed = test::run_celkit(build(out) + " --shard 1/2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("31 frames: 26 built, 5 already done"), std::string::npos) << resumed.output;
  ASSERT_EQ(test::run_celkit("library merge " + out.string()).exit_code, 0);
  expect_same_library(single(), out);
  for (const auto& entry : fs::recursive_directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".celkit-tmp-"), std::string::npos) << entry.path();
}

TEST_F(ArchiveScale, IndexRowShardsJoinIntoTheIndexOneSearchMakes) {
  const fs::path lib = test::scratch_dir("index") / "lib";
  fs::copy(single(), lib, fs::copy_options::recursive);
  const auto whole = test::run_celkit("library index " + lib.string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_NE(whole.output.find("; built in"), std::string::npos) << whole.output;
  const std::string searched = bytes_of(lib / "index.json");
  fs::remove(lib / "index.json");
  for (const char* shard : {"0/2", "1/2"}) {
    const auto rows = test::run_celkit("library index " + lib.string() + " --shard " + shard);
    ASSERT_EQ(rows.exit_code, 0) << rows.output;
  }
  EXPECT_NE(test::run_celkit("library index " + lib.string() + " --shard 1/2").output.find("neighbours of 31 frames"),
            std::string::npos);
  const auto joined = test::run_celkit("library index " + lib.string());
  ASSERT_EQ(joined.exit_code, 0) << joined.output;
  EXPECT_NE(joined.output.find("joined from its row shards"), std::string::npos) << joined.output;
  EXPECT_TRUE(bytes_of(lib / "index.json") == searched);
  // Rows of another sharding that is not complete are not joined: the index is searched again.
  fs::remove(lib / "index.json");
  fs::remove_all(lib / "shards");
  ASSERT_EQ(test::run_celkit("library index " + lib.string() + " --shard 0/3").exit_code, 0);
  const auto partial = test::run_celkit("library index " + lib.string());
  EXPECT_NE(partial.output.find("; built in"), std::string::npos) << partial.output;
  EXPECT_TRUE(bytes_of(lib / "index.json") == searched);
}

TEST_F(ArchiveScale, AShardRecordsAFrameItCannotReadGoesOnAndTheMergeReportsIt) {
  const fs::path dir = test::scratch_dir("unreadable"), in = dir / "in", out = dir / "lib";
  fs::create_directories(in);
  for (const char* n : {"0000", "0001", "0002"})
    fs::copy(fs::path(frames()) / ("frame_" + std::string(n) + ".jpg"), in);
  std::ofstream(in / "frame_0003.jpg") << "not a jpeg";
  const std::string build = "library build --model " + model().string() + " -o " + out.string() + " " + in.string();
  const auto good = test::run_celkit(build + " --shard 0/2");
  ASSERT_EQ(good.exit_code, 0) << good.output;
  const auto bad = test::run_celkit(build + " --shard 1/2");
  EXPECT_EQ(bad.exit_code, 0) << bad.output;  // recorded, and the shard goes on and ends well
  EXPECT_NE(bad.output.find("2 frames: 2 built, 0 already done, 1 failed"), std::string::npos) << bad.output;
  const auto merged = test::run_celkit("library merge " + out.string());
  EXPECT_EQ(merged.exit_code, 2) << merged.output;
  EXPECT_NE(merged.output.find("1 of 4 frames failed; their errors are in"), std::string::npos) << merged.output;
  const nlohmann::json manifest = nlohmann::json::parse(bytes_of(out / "manifest.json"));
  ASSERT_EQ(manifest.at("frames").size(), 4u);
  EXPECT_EQ(manifest.at("frames").at(3).at("flags"), nlohmann::json::array({"failed"}));
  EXPECT_TRUE(fs::exists(out / "masks" / "frame_0002.png"));
}

TEST_F(ArchiveScale, BadShardsMergesAndSubmitsAreOneLineErrorsWritingNothing) {
  const fs::path out = test::scratch_dir("bad") / "lib";
  test::expect_input_errors({{build(out) + " --shard 3/3", "--shard 3/3: the shard index must be below the number of shards"},
                             {build(out) + " --shard 0/0", "--shard 0/0: the number of shards must be at least 1"},
                             {build(out) + " --shard two/3", "--shard two/3: expected I/N"},
                             {"library merge " + out.string(), out.string() + ": no such library folder"}},
                            out);
  // Shards of two shardings in one folder.
  ASSERT_EQ(test::run_celkit(build(out) + " --shard 0/2").exit_code, 0);
  ASSERT_EQ(test::run_celkit(build(out) + " --shard 1/3").exit_code, 0);
  test::expect_input_error(test::run_celkit("library merge " + out.string()), "belong to different builds",
                           out / "manifest.json");
  // sbatch not on the PATH: refused before anything is written.
  const fs::path submitted = test::scratch_dir("nosbatch") / "lib";
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", "/nonexistent", 1);
  const auto refused = test::run_celkit("library submit --slurm --model " + model().string() + " -o " +
                                        submitted.string() + " " + frames());
  ::setenv("PATH", path.c_str(), 1);
  test::expect_input_error(refused, "sbatch: not found on the PATH", submitted);
}

// A real one-node Slurm cluster, from Debian's slurm-wlm and munge, in a folder of its own and on
// ports of this process's own.
class SlurmCluster : public ArchiveScale {
 protected:
  static void SetUpTestSuite() {
    ArchiveScale::SetUpTestSuite();
    cluster_ = new fs::path(test::scratch_dir("slurm"));
    const std::string port = std::to_string(20000 + 2 * (::getpid() % 10000));
    const std::string script = (test::data_dir().parent_path() / "scripts" / "slurm-cluster.sh").string();
    const std::string start = "CELKIT_SLURM_PORT=" + port + " '" + script + "' start '" + cluster_->string() + "' 2>&1";
    started_ = std::system(start.c_str()) == 0;
    ::setenv("SLURM_CONF", (*cluster_ / "slurm.conf").c_str(), 1);
  }
  static void TearDownTestSuite() {
    const std::string script = (test::data_dir().parent_path() / "scripts" / "slurm-cluster.sh").string();
    std::system(("'" + script + "' stop '" + cluster_->string() + "' >/dev/null 2>&1").c_str());
    delete cluster_;
    ArchiveScale::TearDownTestSuite();
  }
  void SetUp() override {
    ASSERT_TRUE(started_) << "the Slurm daemons could not start (the test needs root and the slurm-wlm and munge packages); see " << *cluster_ << "/log";
  }

  static fs::path* cluster_;
  static bool started_;
};
fs::path* SlurmCluster::cluster_ = nullptr;
bool SlurmCluster::started_ = false;

// The index's neighbours, graph and embedding, without the frames' stamps (which name each
// library's own mask files and times).
nlohmann::json index_without_stamps(const fs::path& library) {
  nlohmann::json doc = nlohmann::json::parse(bytes_of(library / "index.json"));
  doc.erase("frames");
  return doc;
}

TEST_F(SlurmCluster, ArrayJobsBuildAndIndexTheLibraryOneMachineMakes) {
  const fs::path out = test::scratch_dir("submitted") / "lib";
  const auto submitted = test::run_celkit("library submit --slurm --array-size 3 --wait --index --model " +
                                          model().string() + " -o " + out.string() + " " + frames());
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  EXPECT_NE(submitted.output.find("(3 tasks)"), std::string::npos) << submitted.output;
  for (const char* script : {"build.sbatch", "merge.sbatch", "index.sbatch", "index-join.sbatch", "frames.txt", "jobs.json"})
    EXPECT_TRUE(fs::exists(out / "slurm" / script)) << script;
  EXPECT_NE(bytes_of(out / "slurm" / "build.sbatch").find("#SBATCH --array=0-2"), std::string::npos);
  ASSERT_FALSE(fs::exists(single() / "index.json"));
  expect_same_library(single(), out);  // every file of the local build; the index is compared next
  ASSERT_EQ(test::run_celkit("library index " + single().string()).exit_code, 0);
  EXPECT_EQ(index_without_stamps(out), index_without_stamps(single()));
}

TEST_F(SlurmCluster, AFailedTaskCancelsTheMergeAndTheWaitSaysWhere) {
  const fs::path out = test::scratch_dir("failing") / "lib";
  fs::create_directories(out);
  const fs::path doomed = out.parent_path() / "doomed-model.json";
  fs::copy_file(model(), doomed);
  // The model is gone when the tasks start: every task fails, so the merge can never run.
  const auto submitted = test::run_celkit("library submit --slurm --array-size 2 --wait --model " + doomed.string() +
                                          " -o " + out.string() + " --sbatch=--begin=now+2 " + frames() +
                                          " 2>&1 & sleep 1; rm '" + doomed.string() + "'; wait $!");
  EXPECT_EQ(submitted.exit_code, 1) << submitted.output;
  EXPECT_NE(submitted.output.find("(the build) ended FAILED, so the jobs after it were cancelled"), std::string::npos)
      << submitted.output;
  EXPECT_FALSE(fs::exists(out / "manifest.json"));
}

}  // namespace
}  // namespace celkit
