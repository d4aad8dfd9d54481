#include <celkit/contour/boundary_trace.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "contour/shapes.h"

namespace celkit::contour {
namespace {

double signed_area(const Boundary& b) {
  double a = 0;
  for (std::size_t i = 0, j = b.samples.size() - 1; i < b.samples.size(); j = i++) {
    const auto p = b.samples[j].position, q = b.samples[i].position;
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

TEST(BoundaryTrace, SquareGivesItsCracksClockwiseWithOutwardNormals) {
  cv::Mat mask(20, 20, CV_8U, cv::Scalar(0));
  mask(cv::Rect(5, 6, 8, 4)).setTo(255);  // pixels x 5..12, y 6..9: edges at x 4.5, 12.5, y 5.5, 9.5
  const auto boundaries = trace_boundaries(mask);
  ASSERT_EQ(boundaries.size(), 1u);
  const Boundary& b = boundaries[0];
  EXPECT_FALSE(b.hole);
  EXPECT_EQ(b.samples.size(), 2u * (8 + 4));  // one sample per crack of the perimeter
  EXPECT_GT(signed_area(b), 0);              // clockwise on screen (y down)
  EXPECT_NEAR(signed_area(b), 8 * 4, 8);     // a polygon through crack midpoints cuts the corners
  for (const auto& s : b.samples) {
    const bool on_vertical = s.position.x == 4.5 || s.position.x == 12.5;
    const bool on_horizontal = s.position.y == 5.5 || s.position.y == 9.5;
    EXPECT_TRUE(on_vertical != on_horizontal) << s.position;
    EXPECT_NEAR(cv::norm(s.normal), 1.0, 1e-12);
    // Outward: the normal points away from the square's centre (8.5, 7.5).
    EXPECT_GT((s.position - cv::Point2d(8.5, 7.5)).dot(s.normal), 0) << s.position;
  }
}

TEST(BoundaryTrace, HolesPointIntoTheHoleAndSpecksAreDropped) {
  cv::Mat mask = shapes::disc({60, 60}, {30, 30}, 20);
  cv::circle(mask, {30, 30}, 6, 0, cv::FILLED);
  mask.at<uchar>(2, 2) = 255;  // a one-pixel speck
  const auto boundaries = trace_boundaries(mask);
  ASSERT_EQ(boundaries.size(), 2u);
  for (const auto& b : boundaries) {
    const double sign = b.hole ? -1 : 1;  // a hole's outside is towards the centre
    EXPECT_EQ(signed_area(b) > 0, !b.hole);
    for (const auto& s : b.samples) EXPECT_GT(sign * (s.position - cv::Point2d(30, 30)).dot(s.normal), 0);
  }
}

TEST(BoundaryTrace, EmptyMaskHasNoContour) {
  EXPECT_TRUE(trace_boundaries(cv::Mat(10, 10, CV_8U, cv::Scalar(0))).empty());
}

}  // namespace
}  // namespace celkit::contour
