#include <celkit/contour/layer_inbetween.h>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/contour/polygon_raster.h>
#include <celkit/core/error.h>
#include <celkit/core/mask_metrics.h>
#include "contour/shapes.h"

namespace celkit::contour {
namespace {

const cv::Size kSize(160, 130);

double equivalent_radius(const cv::Mat& mask) { return std::sqrt(cv::countNonZero(mask) / std::numbers::pi); }

TEST(LayerInbetween, IdenticalKeysGiveTheKeyBack) {
  const cv::Mat key = shapes::blob(kSize);
  const LayerInbetween layer(key, key);
  for (double t : {0.0, 0.25, 0.5, 1.0}) EXPECT_GE(iou(layer.at(t).mask, key), 0.999) << "t " << t;
}

TEST(LayerInbetween, TranslatedShapeMovesWithT) {
  const cv::Mat a = shapes::blob(kSize), b = shapes::blob(kSize, {14, 9});
  for (Alignment alignment : {Alignment::Centroid, Alignment::Icp, Alignment::BestOverlap}) {
    ContourOptions options;
    options.alignment = alignment;
    const LayerInbetween layer(a, b, options);
    for (double t : {0.25, 0.5}) {
      // The shape at t is key A moved by t of the way (14, 9): compare on the doubled grid.
      cv::Mat expected;
      cv::warpAffine(a, expected, cv::Matx23d(1, 0, 14 * t, 0, 1, 9 * t), kSize, cv::INTER_LINEAR);
      EXPECT_GE(iou(layer.at(t).mask, expected > 127), 0.97) << "t " << t;
      const cv::Moments m = cv::moments(layer.at(t).mask, true);
      const cv::Point2d ca = mask_centroid(a);
      EXPECT_NEAR(m.m10 / m.m00, ca.x + 14 * t, 0.3);
      EXPECT_NEAR(m.m01 / m.m00, ca.y + 9 * t, 0.3);
    }
  }
}

TEST(LayerInbetween, RotatedShapeTurnsHalfWayAtTheMiddle) {
  // Key B is key A turned by 20 degrees about its centroid. Aligned by ICP (which the best-overlap
  // choice picks here), the inbetween at t is key A turned by 20 t degrees.
  const cv::Mat a = shapes::blob(kSize);
  const cv::Point2d c = mask_centroid(a);
  const auto turned = [&](double degrees) {
    cv::Mat m;
    cv::warpAffine(a, m, cv::getRotationMatrix2D(c, -degrees, 1.0), kSize, cv::INTER_LINEAR);
    return cv::Mat(m > 127);
  };
  for (Alignment alignment : {Alignment::Icp, Alignment::BestOverlap}) {
    ContourOptions options;
    options.alignment = alignment;
    const LayerInbetween layer(a, turned(20), options);
    EXPECT_NEAR(layer.surface().motion.angle * 180 / std::numbers::pi, 20, 0.5);
    EXPECT_GE(iou(layer.at(0.5).mask, turned(10)), 0.97);
    EXPECT_LT(iou(layer.at(0.5).mask, turned(0)), 0.95);  // it really turned
  }
}

TEST(LayerInbetween, GrowingDiscPassesTheIntermediateRadius) {
  // Radii 30 -> 50 about one centre. The surface is a cone: its slice at t has radius
  // 30 + 20 t. Sec. 4.1's reassembly then scales to the interpolated area,
  // radius sqrt((1 - t) 30^2 + t 50^2).
  const cv::Mat a = shapes::disc(kSize, {80, 65}, 30), b = shapes::disc(kSize, {80, 65}, 50);
  const LayerInbetween layer(a, b);
  for (double t : {0.25, 0.5, 0.75}) {
    const LayerSlice slice = layer.at(t);
    EXPECT_NEAR(std::sqrt(slice.area_before_scaling / std::numbers::pi), 30 + 20 * t, 0.5) << "t " << t;
    EXPECT_NEAR(equivalent_radius(slice.mask), std::sqrt((1 - t) * 900 + t * 2500), 0.3) << "t " << t;
  }
}

TEST(LayerInbetween, MeshSliceAgreesWithTheImplicitFunctionWithinAPixel) {
  const cv::Mat a = shapes::blob(kSize), b = shapes::disc(kSize, {70, 62}, 36);
  ContourOptions options;
  options.alignment = Alignment::None;
  const LayerInbetween layer(a, b, options);
  const LayerSurface& surface = layer.surface();
  for (double t : {0.3, 0.5, 0.8}) {
    const double z = t * surface.key_spacing;
    // The slice, rasterised in the working frame, against the sign of s(x, y, z) at each pixel.
    const cv::Mat sliced = rasterize_polygons(layer.mesh().slicer.slice(z), surface.inside_a.size());
    cv::Mat direct(surface.inside_a.size(), CV_8U, cv::Scalar(0));
    for (int y = 0; y < direct.rows; ++y)
      for (int x = 0; x < direct.cols; ++x)
        if ((*surface.surface)(x, y, z) < 0) direct.at<uchar>(y, x) = 255;
    // Every pixel where the two differ lies within one pixel of the direct boundary.
    cv::Mat edge;
    cv::morphologyEx(direct, edge, cv::MORPH_GRADIENT, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    const cv::Mat differ = sliced != direct;
    EXPECT_EQ(cv::countNonZero(differ & ~edge), 0) << "t " << t;
    EXPECT_GE(iou(sliced, direct), 0.99) << "t " << t;
  }
}

TEST(LayerInbetween, UserConstraintPointIsOnTheInbetween) {
  const cv::Mat a = shapes::disc(kSize, {80, 65}, 30), b = shapes::disc(kSize, {80, 65}, 34);
  LayerEdits edits;
  edits.constraints.push_back({{80 + 40, 65}, 0.5});  // pull the right side out to radius 40
  ContourOptions options;
  options.alignment = Alignment::None;
  const LayerInbetween plain(a, b, options), pulled(a, b, options, edits);
  const auto right_edge = [](const cv::Mat& m) {
    int x = 79;
    while (x + 1 < m.cols && m.at<uchar>(65, x + 1)) ++x;
    return x;
  };
  const LayerSlice slice = pulled.at(0.5);
  EXPECT_LE(right_edge(plain.at(0.5).mask), 113);
  // The constraint point is on the raw slice; reassembly then rescales to the keys' mean area.
  EXPECT_GE(right_edge(slice.mask), 116);
}

TEST(RigidMotion, ProcrustesIsExactAndIcpFindsARotation) {
  const cv::Point2d pivot(50, 40);
  RigidMotion truth;
  truth.pivot = pivot, truth.angle = 0.2, truth.shift = {3, -2};
  std::vector<cv::Point2d> a{{10, 10}, {80, 20}, {40, 70}, {60, 55}}, b;
  for (const auto& p : a) b.push_back(truth.at(1.0, p));
  const RigidMotion fit = fit_rigid_motion(a, b, pivot);
  EXPECT_NEAR(fit.angle, 0.2, 1e-12);
  EXPECT_NEAR(fit.shift.x, 3, 1e-12);
  EXPECT_NEAR(fit.shift.y, -2, 1e-12);
  EXPECT_NEAR(cv::norm(fit.inverse_at(0.5, fit.at(0.5, {7, 9})) - cv::Point2d(7, 9)), 0, 1e-12);

  // A blob turned by 8 degrees about its centroid: ICP from the centroids finds the turn.
  const cv::Mat key_a = shapes::blob(kSize);
  const cv::Point2d c = mask_centroid(key_a);
  cv::Mat key_b;
  cv::warpAffine(key_a, key_b, cv::getRotationMatrix2D(c, -8.0, 1.0), kSize, cv::INTER_NEAREST);
  const RigidMotion icp = icp_alignment(trace_boundaries(key_a), trace_boundaries(key_b), centroid_alignment(key_a, key_b));
  EXPECT_NEAR(icp.angle * 180 / std::numbers::pi, 8.0, 0.5);
  EXPECT_GT(aligned_overlap(key_a, key_b, icp), 0.97);
}

TEST(LayerInbetween, BadInputIsAnInputError) {
  const cv::Mat key = shapes::blob(kSize);
  EXPECT_THROW(LayerInbetween(key, cv::Mat(kSize, CV_8U, cv::Scalar(0))), InputError);
  EXPECT_THROW(LayerInbetween(key, shapes::blob({200, 200})), InputError);
  const LayerInbetween layer(key, key);
  EXPECT_THROW(layer.at(1.5), InputError);
  EXPECT_THROW(layer.at(std::nan("")), InputError);
}

}  // namespace
}  // namespace celkit::contour
