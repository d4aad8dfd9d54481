#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>

#include <fstream>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace celkit {
namespace {

TEST(FrameSequence, ListsImagesInNameOrderAndFindsNeighbours) {
  const auto dir = test::scratch_dir("seq");
  for (const char* name : {"f_0002.png", "f_0000.png", "f_0001.png", "notes.txt", ".hidden.png"})
    std::ofstream(dir / name) << "x";
  const auto frames = list_frames(dir);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].filename(), "f_0000.png");
  EXPECT_EQ(frames[2].filename(), "f_0002.png");
  const AdjacentFrames middle = adjacent_frames(dir / "f_0001.png");
  ASSERT_TRUE(middle.previous && middle.next);
  EXPECT_EQ(middle.previous->filename(), "f_0000.png");
  EXPECT_EQ(middle.next->filename(), "f_0002.png");
  EXPECT_FALSE(adjacent_frames(dir / "f_0000.png").previous);
  EXPECT_EQ(expand_frame_arguments({(dir / "f_000[01].png").string()}).size(), 2u);
  EXPECT_THROW(expand_frame_arguments({(dir / "*.jpg").string()}), InputError);
}

}  // namespace
}  // namespace celkit
