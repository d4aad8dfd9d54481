#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>

#include <fstream>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace celkit {
namespace {

int files_in(const std::filesystem::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicWrite, FailedWriteLeavesNothing) {
  const auto dir = test::scratch_dir("fail");
  EXPECT_THROW(write_atomically(dir / "out.txt",
                                [](const std::filesystem::path& tmp) {
                                  std::ofstream(tmp) << "half";
                                  throw InputError("interrupted");
                                }),
               InputError);
  EXPECT_EQ(files_in(dir), 0);
}

TEST(AtomicWrite, ReplacesOnlyWhenComplete) {
  const auto dir = test::scratch_dir("replace");
  write_text_atomically(dir / "out.txt", "first");
  write_text_atomically(dir / "out.txt", "second");
  std::ifstream in(dir / "out.txt");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "second");
  EXPECT_EQ(files_in(dir), 1);
}

TEST(AtomicWrite, StaleTemporariesAreRemoved) {
  const auto dir = test::scratch_dir("stale");
  std::ofstream(dir / ".mask.celkit-tmp-123-0.png") << "x";
  std::ofstream(dir / "keep.png") << "x";
  std::filesystem::create_directories(dir / "reduction_100");  // a job's subfolder
  std::ofstream(dir / "reduction_100" / ".frame.celkit-tmp-123-1.png") << "x";
  std::ofstream(dir / "reduction_100" / "frame.png") << "x";
  EXPECT_EQ(remove_stale_temporaries(dir), 2);
  EXPECT_EQ(files_in(dir), 2);  // keep.png and the subfolder
  EXPECT_EQ(files_in(dir / "reduction_100"), 1);
}

}  // namespace
}  // namespace celkit
