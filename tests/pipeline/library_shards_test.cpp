// Shards of a library build (library_shards.h): the I/N parser, the runs of frames each shard
// builds, and the folder lock that lets shards write one folder together while keeping a run
// that needs it alone out.
#include <unistd.h>

#include <gtest/gtest.h>

#include <celkit/core/error.h>
#include <celkit/core/output_lock.h>
#include <celkit/pipeline/library_shards.h>

#include "support/test_support.h"

namespace celkit::pipeline {
namespace {

std::string refusal(const std::string& text) {
  try {
    parse_shard(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(LibraryShards, ParsesIOfNAndRefusesEverythingElseNamingIt) {
  const Shard s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_EQ(to_string(s), "2/5");
  EXPECT_NE(refusal("3/3").find("--shard 3/3: the shard index must be below the number of shards (0 to 2)"), std::string::npos);
  EXPECT_NE(refusal("0/0").find("--shard 0/0: the number of shards must be at least 1"), std::string::npos);
  for (const std::string bad : {"", "1", "1/", "/4", "a/4", "1/4x", "-1/4", "1 /4", "1/4/5"})
    EXPECT_NE(refusal(bad).find("expected I/N"), std::string::npos) << bad;
}

TEST(LibraryShards, ShardsTileTheSequenceInConsecutiveRunsOfNearlyEqualLength) {
  for (const std::size_t frames : {0, 1, 7, 61, 1000})
    for (const std::size_t count : {1, 2, 3, 8, 64}) {
      std::size_t next = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const auto [begin, end] = shard_frames({i, count}, frames);
        EXPECT_EQ(begin, next) << i << "/" << count << " of " << frames;
        EXPECT_LE(end - begin, frames / count + 1);
        EXPECT_GE(end - begin, frames / count);
        next = end;
      }
      EXPECT_EQ(next, frames);
    }
  const auto [begin, end] = shard_frames({2, 3}, 61);  // 20, 20, 21
  EXPECT_EQ(begin, 40u);
  EXPECT_EQ(end, 61u);
  EXPECT_EQ(shard_folder("lib", {2, 3}), std::filesystem::path("lib/shards/0002-of-0003"));
}

TEST(LibraryShards, ShardsShareAFolderThatARunAloneCannotEnter) {
  const auto dir = test::scratch_dir("locks");
  std::optional<OutputLock> first(std::in_place, dir, OutputLock::Mode::Shared);
  const OutputLock second(dir, OutputLock::Mode::Shared);  // shards side by side
  try {
    const OutputLock alone(dir);
    ADD_FAILURE() << "an exclusive lock was taken beside shards";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shard builds are writing here"), std::string::npos) << e.what();
  }
  first.reset();
}

TEST(LibraryShards, AShardCannotEnterAFolderARunHoldsAlone) {
  const auto dir = test::scratch_dir("locks");
  const OutputLock alone(dir);
  try {
    const OutputLock shard(dir, OutputLock::Mode::Shared);
    ADD_FAILURE() << "a shard entered a folder held alone";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another celkit run (process " + std::to_string(::getpid()) + ") is writing here"),
              std::string::npos)
        << e.what();
  }
}

TEST(LibraryShards, TheFrameListFingerprintChangesWithAnyPathOrTheOrder) {
  const std::vector<std::filesystem::path> a = {"f/0.png", "f/1.png"}, b = {"f/1.png", "f/0.png"}, c = {"f/0.png", "f/2.png"};
  EXPECT_EQ(frame_list_fingerprint(a), frame_list_fingerprint(a));
  EXPECT_NE(frame_list_fingerprint(a), frame_list_fingerprint(b));
  EXPECT_NE(frame_list_fingerprint(a), frame_list_fingerprint(c));
  EXPECT_EQ(frame_list_fingerprint(a).substr(0, 2), "2:");
}

}  // namespace
}  // namespace celkit::pipeline
