// The SVG reader on what real files have and on what no drawing has.
#include <celkit/core/error.h>
#include <celkit/core/svg_polylines.h>

#include <algorithm>
#include <cmath>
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

double distance_to(cv::Point2d p, cv::Point2d q) { return cv::norm(p - q); }

TEST(SvgPolylines, ArcsFollowTheirEllipseOnTheSideTheFlagsChoose) {
  // From (0, 0) to (20, 0) on a circle of radius 10: its centre is (10, 0); the sweep flag 1 goes
  // the positive angle way, which on SVG's downward y passes (10, -10), and 0 passes (10, 10).
  // The relative arc's flags need no separators ("0120 0" is 0, 1, 20, 0).
  const SvgPolylines svg = read_svg_polylines(
      svg_file(R"svg(<path d="M0 0 A10 10 0 0 1 20 0"/><path d="M0 0 A10 10 0 0 0 20 0"/><path d="M0 0 a10 10 0 0120 0"/>)svg"));
  ASSERT_EQ(svg.polylines.size(), 3u);
  for (const auto& line : svg.polylines) {
    EXPECT_EQ(line.front(), cv::Point2d(0, 0));
    EXPECT_EQ(line.back(), cv::Point2d(20, 0));
    for (const auto& p : line) EXPECT_NEAR(distance_to(p, {10, 0}), 10, 1e-9);
    EXPECT_LE(line.size(), 1u + static_cast<std::size_t>(std::ceil(10 * CV_PI / 0.5)));
  }
  const auto lowest = [](const std::vector<cv::Point2d>& line, double sign) {
    double y = 0;
    for (const auto& p : line) y = std::min(y, sign * p.y);
    return sign * y;
  };
  EXPECT_NEAR(lowest(svg.polylines[0], 1), -10, 0.05);
  EXPECT_NEAR(lowest(svg.polylines[1], -1), 10, 0.05);
  EXPECT_EQ(svg.polylines[2], svg.polylines[0]);
}

TEST(SvgPolylines, AnArcTooSmallToReachIsScaledUpToAHalfEllipse) {
  // Radius 1 cannot span 20 units: F.6.6 scales it to 10, the half circle through (10, +-10).
  const SvgPolylines svg = read_svg_polylines(svg_file(R"svg(<path d="M0 0 A1 1 0 0 1 20 0"/>)svg"));
  ASSERT_EQ(svg.polylines.size(), 1u);
  for (const auto& p : svg.polylines[0]) EXPECT_NEAR(distance_to(p, {10, 0}), 10, 1e-9);
}

TEST(SvgPolylines, SmoothAndQuadraticCurvesReflectTheirControlPoints) {
  // Q0 0 10 20 20 0 peaks at its midpoint (10, 10). T reflects the control point (5, 10) about
  // (10, 0) to (15, -10): the second half dips to -5. S reflects the cubic's (10, 10) about
  // (10, 0) to (10, -10), so the second cubic's lowest point is -7.5, at (15, -7.5).
  const SvgPolylines svg = read_svg_polylines(
      svg_file(R"svg(<path d="M0 0 Q10 20 20 0"/><path d="M0 0 Q5 10 10 0 T20 0"/><path d="M0 0 C0 10 10 10 10 0 s10 -10 10 0"/>)svg"));
  ASSERT_EQ(svg.polylines.size(), 3u);
  const auto extreme = [](const std::vector<cv::Point2d>& line, bool highest) {
    cv::Point2d best = line.front();
    for (const auto& p : line)
      if (highest ? p.y > best.y : p.y < best.y) best = p;
    return best;
  };
  // The samples are at most 0.5 apart, and the curves flat at their extremes.
  const auto near = [&](cv::Point2d p, cv::Point2d expected) {
    EXPECT_NEAR(p.y, expected.y, 0.01) << p;
    EXPECT_NEAR(p.x, expected.x, 0.5) << p;
  };
  near(extreme(svg.polylines[0], true), {10, 10});
  near(extreme(svg.polylines[1], false), {15, -5});
  near(extreme(svg.polylines[2], false), {15, -7.5});
  EXPECT_EQ(svg.polylines[2].back(), cv::Point2d(20, 0));
}

TEST(SvgPolylines, GroupsTransformsComposeWithTheirElements) {
  // translate(10 0) scale(2) maps (1, 1) to (12, 2); rotate(90 5 5) turns (5, 0) about (5, 5) to
  // (10, 5); skewX(45) maps (0, 3) to (3, 3); matrix(0 1 -1 0 0 0) is a quarter turn.
  const SvgPolylines svg = read_svg_polylines(svg_file(
      R"svg(<g transform="translate(10 0)"><g transform="scale(2)"><path d="M1 1 L2 2"/></g></g>)svg"
      R"svg(<path transform="rotate(90 5 5)" d="M5 0 L5 1"/><path transform="skewX(45)" d="M0 0 L0 3"/>)svg"
      R"svg(<g transform="matrix(0 1 -1 0 0 0)"><path d="M1 0 L2 0"/></g>)svg"));
  ASSERT_EQ(svg.polylines.size(), 4u);
  EXPECT_EQ(svg.polylines[0], (std::vector<cv::Point2d>{{12, 2}, {14, 4}}));
  EXPECT_LT(distance_to(svg.polylines[1].front(), {10, 5}), 1e-9);
  EXPECT_LT(distance_to(svg.polylines[2].back(), {3, 3}), 1e-9);
  EXPECT_LT(distance_to(svg.polylines[3].front(), {0, 1}), 1e-9);
  EXPECT_LT(distance_to(svg.polylines[3].back(), {0, 2}), 1e-9);
}

TEST(SvgPolylines, BasicShapesAreTheirOutlines) {
  const SvgPolylines svg = read_svg_polylines(svg_file(
      R"svg(<line x1="1" y1="2" x2="3" y2="4"/><polyline points="0,0 10,0 10,10"/><polygon points="0 0 5 0 5 5"/>)svg"
      R"svg(<rect x="10" y="20" width="30" height="40"/><circle cx="50" cy="50" r="10"/><ellipse cx="50" cy="50" rx="20" ry="5"/>)svg"
      R"svg(<rect x="0" y="0" width="20" height="10" rx="5"/><rect width="0" height="5"/>)svg"));
  ASSERT_EQ(svg.polylines.size(), 7u);
  EXPECT_EQ(svg.polylines[0], (std::vector<cv::Point2d>{{1, 2}, {3, 4}}));
  EXPECT_EQ(svg.polylines[1], (std::vector<cv::Point2d>{{0, 0}, {10, 0}, {10, 10}}));
  EXPECT_EQ(svg.polylines[2], (std::vector<cv::Point2d>{{0, 0}, {5, 0}, {5, 5}, {0, 0}}));
  EXPECT_EQ(svg.polylines[3], (std::vector<cv::Point2d>{{10, 20}, {40, 20}, {40, 60}, {10, 60}, {10, 20}}));
  EXPECT_EQ(svg.closed, (std::vector<bool>{false, false, true, true, true, true, true}));
  for (const auto& p : svg.polylines[4]) EXPECT_NEAR(distance_to(p, {50, 50}), 10, 1e-9);
  for (const auto& p : svg.polylines[5]) EXPECT_NEAR(std::pow((p.x - 50) / 20, 2) + std::pow((p.y - 50) / 5, 2), 1, 1e-9);
  // The rounded rectangle: its straight sides between the corners' quarter circles of radius 5.
  for (const auto& p : svg.polylines[6]) {
    const cv::Point2d corner(std::clamp(p.x, 5.0, 15.0), std::clamp(p.y, 5.0, 5.0));
    EXPECT_NEAR(distance_to(p, corner), 5, 1e-9) << p;
  }
}

TEST(SvgPolylines, OnlyWhatIsDrawnIsRead) {
  // Definitions, clip paths and hidden elements draw nothing; a comment is no element; single
  // quotes are quotes; an SVG namespace prefix names the same elements.
  const SvgPolylines svg = read_svg_polylines(svg_file(
      R"svg(<defs><path d="M0 0 L1 1"/></defs><clipPath><rect width="5" height="5"/></clipPath>)svg"
      R"svg(<!-- <path d="M0 0 L2 2"/> --><g style="display: none"><path d="M0 0 L3 3"/></g><path display="none" d="M0 0 L4 4"/>)svg"
      R"svg(<path d='M0 0 L5 5'/><svg:path xmlns:svg="http://www.w3.org/2000/svg" d="M0 0 L6 6"/>)svg"));
  ASSERT_EQ(svg.polylines.size(), 2u);
  EXPECT_EQ(svg.polylines[0].back(), cv::Point2d(5, 5));
  EXPECT_EQ(svg.polylines[1].back(), cv::Point2d(6, 6));
}

TEST(SvgPolylines, WithoutAViewBoxTheSizeInAbsoluteUnitsIsTheUserSpace) {
  const auto path = test::scratch_dir("svg") / "sized.svg";
  std::ofstream(path) << R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="75pt" height="2in"><path d="M0 0 L1 1"/></svg>)svg";
  const SvgPolylines svg = read_svg_polylines(path);
  EXPECT_EQ(svg.view_origin, cv::Point2d(0, 0));
  EXPECT_NEAR(svg.view_box.width, 100, 1e-9);
  EXPECT_NEAR(svg.view_box.height, 192, 1e-9);
}

TEST(SvgPolylines, WhatItCannotReadIsAOneLineErrorNamingTheFile) {
  const auto message = [](const std::filesystem::path& path) {
    try {
      read_svg_polylines(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const auto bad = [&](const std::string& body, const std::string& fault) {
    const std::string m = message(svg_file(body));
    EXPECT_NE(m.find("d.svg: "), std::string::npos) << m;
    EXPECT_NE(m.find(fault), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  };
  bad(R"svg(<path d="M0 0 L1"/>)svg", "a number expected");
  bad(R"svg(<path d="M0 0 B1 1"/>)svg", "unsupported command 'B'");
  bad(R"svg(<path d="M0 0 A1 1 0 2 1 5 5"/>)svg", "an arc flag");
  bad(R"svg(<path transform="spin(3)" d="M0 0 L1 1"/>)svg", "unsupported transform");
  bad(R"svg(<use href="#a"/>)svg", "<use>");
  bad(R"svg(<path d="M0 0 L1 1">)svg", "not XML");
  const auto path = test::scratch_dir("svg") / "html.svg";
  std::ofstream(path) << "<html><path d=\"M0 0 L1 1\"/></html>";
  EXPECT_NE(message(path).find("no <svg> element"), std::string::npos);
}

}  // namespace
}  // namespace celkit
