// The SVG reader on what real files have and on what no drawing has.
#include <celkit/core/error.h>
#include <celkit/core/svg_polylines.h>

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace celkit {
namespace {

std::filesystem::path svg_file(const std::string& body, const std::string& view_box = "0 0 100 100") {
  const auto path = test::scratch_dir("svg") / "d.svg";
  std::ofstream(path) << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox=")" << view_box << R"(">)" << body << "</svg>";
  return path;
}

TEST(SvgPolylines, AVeryLongPathIsRead) {
  // 20,000 line-tos, some 300 kB of path data: the regex the reader used to scan tags with
  // overflowed the stack on it (found by the kill test, on a contour SVG).
  std::ostringstream d;
  d << "M0 0";
  for (int i = 1; i <= 20000; ++i) d << " L" << (i % 100) << "." << (i % 7) << " " << (i / 200) << ".25";
  const SvgPolylines svg = read_svg_polylines(svg_file("<path d=\"" + d.str() + "\"/>"));
  ASSERT_EQ(svg.polylines.size(), 1u);
  EXPECT_EQ(svg.polylines[0].size(), 20001u);
}

TEST(SvgPolylines, TagsAndAttributesAreFoundByNameOnly) {
  // <pathway> is no path, "id" contains "d" but is not it, and a transform applies.
  const SvgPolylines svg = read_svg_polylines(
      svg_file(R"x(<pathway d="M0 0 L9 9"/><path id="M5 5 L6 6" transform="translate(10, 20)" d="M1 2 L3 4"/>)x"));
  ASSERT_EQ(svg.polylines.size(), 1u);
  EXPECT_EQ(svg.polylines[0].front(), cv::Point2d(11, 22));
  EXPECT_EQ(svg.polylines[0].back(), cv::Point2d(13, 24));
}

TEST(SvgPolylines, WhatNoDrawingHoldsIsRefused) {
  EXPECT_THROW(read_svg_polylines(svg_file(R"(<path d="M0 0 L1e300 5"/>)")), InputError);
  EXPECT_THROW(read_svg_polylines(svg_file(R"(<path d="M0 0 L2e6 5"/>)")), InputError);
  EXPECT_THROW(read_svg_polylines(svg_file(R"(<path d="M0 0 L1 1"/>)", "0 0 1e300 100")), InputError);
  EXPECT_THROW(read_svg_polylines(svg_file(R"(<path d="M0 0 C1e300 0 0 1e300 5 5"/>)")), InputError);
  // Four curves of 3 million units each flatten to 24 million points at 0.5 a step.
  std::string curves = "M-900000 -900000";
  for (int i = 0; i < 4; ++i) curves += " C900000 -900000 900000 900000 -900000 900000";
  try {
    read_svg_polylines(svg_file("<path d=\"" + curves + "\"/>"));
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 20 million points"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace celkit
