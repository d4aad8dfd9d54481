// Sec. 4.3's choice of texture on exact cases: the registration whose silhouette is closer to the
// contour by the Hausdorff distance, the blend at t, and the places a layer in front hides.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/register/texture_fill.h>

namespace celkit::registration {
namespace {

const cv::Size kSize(200, 120);

cv::Mat box(cv::Rect r) {
  cv::Mat m(kSize, CV_8U, cv::Scalar(0));
  m(r).setTo(255);
  return m;
}

// A flat texture of one colour over `mask`, premultiplied.
cv::Mat texture(const cv::Mat& mask, cv::Scalar colour) {
  cv::Mat t(kSize, CV_32FC4, cv::Scalar::all(0));
  t.setTo(colour, mask);
  return t;
}

TEST(TextureChoice, TheCloserSilhouetteIsUsedAndTheBlendIsWeightedByT) {
  const cv::Mat contour = box({50, 30, 100, 60});
  const cv::Mat er1 = texture(box({50, 30, 100, 60}), {1, 0, 0, 1});
  const cv::Mat er2 = texture(box({55, 30, 100, 60}), {0, 0, 1, 1});  // 5 px off
  const TextureChoice c = choose_texture(er1, er2, contour, 0.25);
  EXPECT_EQ(c.used, TextureDirection::AToB);
  EXPECT_DOUBLE_EQ(c.hausdorff_ab, 0);
  EXPECT_DOUBLE_EQ(c.hausdorff_ba, 5);
  const TextureChoice b = choose_texture(er1, er2, contour, 0.25, TextureDirection::Blend);
  const cv::Vec4f mid = b.texture.at<cv::Vec4f>(60, 100);
  EXPECT_FLOAT_EQ(mid[0], 0.75f);
  EXPECT_FLOAT_EQ(mid[2], 0.25f);
}

// A back layer whose key had a layer in front at x 100..120; at t the layer in front is at
// x 90..110, and the contour has its hole there. ER1 keeps the key's hole; ER2 has the hole
// where it belongs but its outline 3 px off. Only real outlines should decide.
TEST(TextureChoice, WhereALayerInFrontHidesTheLayerOnlyTheRealOutlinesAreCompared) {
  const cv::Rect front_at_t(90, 40, 20, 40), front_in_key(100, 40, 20, 40);
  const cv::Mat contour = box({50, 30, 100, 60}) & ~box(front_at_t);
  const cv::Mat er1 = texture(box({50, 30, 100, 60}) & ~box(front_in_key), {1, 0, 0, 1});
  const cv::Mat er2 = texture(box({53, 30, 100, 60}) & ~box(front_at_t), {0, 0, 1, 1});
  const TextureChoice plain = choose_texture(er1, er2, contour, 0.5, TextureDirection::Closer);
  EXPECT_EQ(plain.used, TextureDirection::BToA);  // the hole's edges, 10 px apart, decide
  EXPECT_DOUBLE_EQ(plain.hausdorff_ab, 10);
  const TextureChoice seen = choose_texture(er1, er2, contour, 0.5, TextureDirection::Closer, box(front_at_t));
  EXPECT_EQ(seen.used, TextureDirection::AToB);  // the sliver between the holes is not an outline
  EXPECT_DOUBLE_EQ(seen.hausdorff_ab, 0);
  EXPECT_DOUBLE_EQ(seen.hausdorff_ba, 3);
}

TEST(TextureFill, TheContourBeyondTheTextureTakesTheNearestColour) {
  cv::Mat t = texture(box({50, 30, 50, 60}), {0.5, 0, 0, 0.5});  // premultiplied: straight red
  t(cv::Rect(100, 30, 50, 60)).setTo(cv::Scalar(0, 0, 0.5, 0.5));  // straight blue beside it
  const cv::Mat filled = fill_contour(t, box({40, 30, 120, 60}));
  EXPECT_EQ(filled.at<cv::Vec4f>(60, 42), cv::Vec4f(1, 0, 0, 1));
  EXPECT_EQ(filled.at<cv::Vec4f>(60, 158), cv::Vec4f(0, 0, 1, 1));
  EXPECT_EQ(filled.at<cv::Vec4f>(10, 100), cv::Vec4f(0, 0, 0, 0));
}

}  // namespace
}  // namespace celkit::registration
