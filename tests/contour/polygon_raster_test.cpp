#include <celkit/contour/polygon_raster.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace celkit::contour {
namespace {

TEST(PolygonRaster, PixelCentresInsideByTheEvenOddRule) {
  // A 10x6 rectangle from (2.5, 3.5) holds the centres x 3..12, y 4..9; a hole holds 4 of them.
  const Polygon outer{{2.5, 3.5}, {12.5, 3.5}, {12.5, 9.5}, {2.5, 9.5}};
  const Polygon hole{{5.5, 5.5}, {5.5, 7.5}, {7.5, 7.5}, {7.5, 5.5}};
  const cv::Mat mask = rasterize_polygons({outer, hole}, {20, 15});
  EXPECT_EQ(cv::countNonZero(mask), 60 - 4);
  EXPECT_EQ(mask.at<uchar>(4, 3), 255);
  EXPECT_EQ(mask.at<uchar>(6, 6), 0);
  EXPECT_EQ(mask.at<uchar>(3, 3), 0);
  // Clipped at the image border without harm.
  EXPECT_EQ(cv::countNonZero(rasterize_polygons({Polygon{{-5, -5}, {3.5, -5}, {3.5, 2.5}, {-5, 2.5}}}, {10, 10})), 4 * 3);
}

}  // namespace
}  // namespace celkit::contour
