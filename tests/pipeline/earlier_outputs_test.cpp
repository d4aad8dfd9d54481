// An earlier run's outputs that a rerun does not write again are removed, and nothing else.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <celkit/pipeline/earlier_outputs.h>

#include "support/test_support.h"

namespace celkit::pipeline {
namespace {
namespace fs = std::filesystem;

void touch(const fs::path& p) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << "x";
}

nlohmann::json listing(std::initializer_list<const char*> paths) {
  nlohmann::json out = nlohmann::json::array();
  for (const char* p : paths) out.push_back({{"path", p}, {"kind", "test"}});
  return out;
}

TEST(EarlierOutputs, RemovesOnlyWhatTheEarlierManifestListedAndThisRunDoesNot) {
  const fs::path dir = test::scratch_dir("earlier_outputs") / "out";
  const fs::path outside = dir.parent_path() / "outside.png";
  for (const char* p : {"a_01.png", "a_02.png", "sub/b.png", "keep/c.png", "notes.txt"}) touch(dir / p);
  touch(outside);
  std::ofstream(dir / "manifest.json")
      << nlohmann::json{{"outputs", listing({"a_01.png", "a_02.png", "sub/b.png", "keep/c.png", "../outside.png", "/etc/hostname"})}};
  const EarlierOutputs earlier(dir);
  earlier.remove_unlisted(listing({"a_01.png", "keep/c.png"}));
  EXPECT_TRUE(fs::exists(dir / "a_01.png"));
  EXPECT_FALSE(fs::exists(dir / "a_02.png"));
  EXPECT_FALSE(fs::exists(dir / "sub"));          // left empty: removed with its file
  EXPECT_TRUE(fs::exists(dir / "keep/c.png"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));     // never listed: the user's
  EXPECT_TRUE(fs::exists(outside));               // outside the folder: never touched
  EXPECT_TRUE(fs::exists(dir / "manifest.json"));
}

TEST(EarlierOutputs, AFolderWithoutAReadableManifestListsNothing) {
  const fs::path dir = test::scratch_dir("earlier_outputs_none") / "out";
  touch(dir / "a_01.png");
  std::ofstream(dir / "manifest.json") << "{not json";
  EarlierOutputs(dir).remove_unlisted(nlohmann::json::array());
  EarlierOutputs(dir / "missing").remove_unlisted(nlohmann::json::array());
  EXPECT_TRUE(fs::exists(dir / "a_01.png"));
}

}  // namespace
}  // namespace celkit::pipeline
