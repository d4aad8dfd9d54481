// Drawing an inbetween with its keys' ink: cases whose every pixel is known - a held stroke
// copies its key, a moved one carries the ink across and blends the keys by t, a key whose
// centreline misses its line is registered onto the other, a wider stroke stretches the inside
// of the line and keeps its edge, a still stroke matched to the wrong line keeps each key's ink
// in place.
#include <celkit/core/key_ink.h>

#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/core/stroke_raster.h>

namespace celkit {
namespace {

constexpr int kWidth = 60, kHeight = 40;

// A key with a horizontal line about row y: rows within `half` of it `grey`, the next row on
// each side 128 (its soft edge), white elsewhere; a speck at (55, 35), far from every stroke.
cv::Mat key_with_line(int y, int half, int grey) {
  cv::Mat key(kHeight, kWidth, CV_8U, cv::Scalar(255));
  key.rowRange(y - half, y + half + 1).setTo(grey);
  key.row(y - half - 1).setTo(128), key.row(y + half + 1).setTo(128);
  key.colRange(0, 5).setTo(255), key.colRange(50, kWidth).setTo(255);
  key.at<std::uint8_t>(35, 55) = 0;
  return key;
}

std::vector<StrokeVertex> along_row(double y, double thickness) {
  std::vector<StrokeVertex> v;
  for (int x = 10; x <= 40; x += 5) v.push_back({{double(x), y}, thickness});
  return v;
}

TracedInbetween one_stroke(double y, double thickness, StrokeOrigin origin) {
  TracedInbetween in;
  in.graph.width = kWidth, in.graph.height = kHeight;
  in.graph.strokes = {{0, 0, 1, along_row(y, thickness)}};
  in.graph.nodes = {{0, {10, y}, {0}}, {1, {40, y}, {0}}};
  in.origins = {std::move(origin)};
  return in;
}

TEST(KeyInk, AHeldStrokeCopiesItsKeyWithinItsBandAndLeavesWhiteBeyond) {
  const cv::Mat a = key_with_line(20, 1, 40), b(kHeight, kWidth, CV_8U, cv::Scalar(0));
  const cv::Mat art = draw_with_key_ink(one_stroke(20, 3, {along_row(20, 3), {}}), a, b, 0.25);
  ASSERT_EQ(art.type(), CV_8U);
  // Band: 1.5 px of line and kKeyInkHaloPx of edge about row 20 (rows 17-23), from x = 10 - 3.5.
  for (int y = 0; y < kHeight; ++y) {
    EXPECT_EQ(art.at<std::uint8_t>(y, 25), std::abs(y - 20) <= 3 ? a.at<std::uint8_t>(y, 25) : 255) << y;
  }
  EXPECT_EQ(art.at<std::uint8_t>(20, 8), 40);
  EXPECT_EQ(art.at<std::uint8_t>(20, 5), 255);     // beyond the round end's band
  EXPECT_EQ(art.at<std::uint8_t>(35, 55), 255);    // the speck is in no stroke's band
}

TEST(KeyInk, AMovedStrokeCarriesBothKeysInkAndBlendsThemByT) {
  // Key A's line at row 10 (grey 100), key B's at row 30 (grey 200), the inbetween at row 20.
  const cv::Mat a = key_with_line(10, 1, 100), b = key_with_line(30, 1, 200);
  const TracedInbetween in = one_stroke(20, 3, {along_row(10, 3), along_row(30, 3)});
  const cv::Mat quarter = draw_with_key_ink(in, a, b, 0.25);
  EXPECT_EQ(quarter.at<std::uint8_t>(20, 25), 125);  // 0.75 x 100 + 0.25 x 200
  EXPECT_EQ(quarter.at<std::uint8_t>(21, 25), 125);
  EXPECT_EQ(quarter.at<std::uint8_t>(22, 25), 128);  // both edges
  EXPECT_EQ(quarter.at<std::uint8_t>(23, 25), 255);
  EXPECT_EQ(quarter.at<std::uint8_t>(10, 25), 255);  // nothing left where the keys' lines were
  EXPECT_EQ(quarter.at<std::uint8_t>(30, 25), 255);
  EXPECT_EQ(draw_with_key_ink(in, a, b, 1.0).at<std::uint8_t>(20, 25), 200);
}

TEST(KeyInk, AStillStrokeMatchedToTheWrongLineKeepsEachKeysInkInPlace) {
  // Both keys hold the same two lines, at rows 12 (grey 100) and 28 (grey 40): nothing moves. The
  // inbetween's stroke matched key A's line at row 12 with key B's at row 28, so it lies at row
  // 20, where neither key has ink. The keys agree where they lie, and not along the match: each
  // key's ink stays in place, dissolved by t, and row 20 stays white.
  cv::Mat a = key_with_line(12, 1, 100);
  a.rowRange(27, 30).setTo(40);
  const cv::Mat b = a.clone();
  const cv::Mat art = draw_with_key_ink(one_stroke(20, 3, {along_row(12, 3), along_row(28, 3)}), a, b, 0.25);
  for (int y = 0; y < kHeight; ++y) {
    const bool in_a_band = std::abs(y - 12) <= 3, in_b_band = std::abs(y - 28) <= 3;
    EXPECT_EQ(art.at<std::uint8_t>(y, 25), in_a_band || in_b_band ? a.at<std::uint8_t>(y, 25) : 255) << y;
  }
  // Where the keys differ (a speck only in key B, inside A's band), they are dissolved by t.
  cv::Mat b_speck = b.clone();
  b_speck.at<std::uint8_t>(14, 30) = 0;
  EXPECT_EQ(draw_with_key_ink(one_stroke(20, 3, {along_row(12, 3), along_row(28, 3)}), a, b_speck, 0.25).at<std::uint8_t>(14, 30),
            96);  // 0.75 x 128 + 0.25 x 0
}

TEST(KeyInk, TheKeysInkIsRegisteredWhereATracedCentrelineMissesItsLine) {
  // Key B's line lies at row 31, but its centreline was traced at row 30. Registered, key B is
  // read 1 px further down than its centreline says (delta = -1 row: key A's samples move by
  // -0.25, B's by +0.75, both round to whole rows), so at t = 1/4 the two lines blend as one:
  // 0.75 x 100 + 0.25 x 200 across rows 19-21, both edges at rows 18 and 22.
  const cv::Mat a = key_with_line(10, 1, 100), b = key_with_line(31, 1, 200);
  const cv::Mat art = draw_with_key_ink(one_stroke(20, 3, {along_row(10, 3), along_row(30, 3)}), a, b, 0.25);
  for (int y = 16; y <= 24; ++y) {
    const int d = std::abs(y - 20);
    EXPECT_EQ(art.at<std::uint8_t>(y, 25), d <= 1 ? 125 : d == 2 ? 128 : 255) << y;
  }
}

TEST(KeyInk, AWiderStrokeStretchesTheInsideOfItsLineAndKeepsItsEdge) {
  // The key's line is 3 rows (half-width 1.5 about row 20 as drawn 3 px wide), its edge 1 row.
  // Drawn 5 px wide: offsets 0-2.5 map to 0-1.5 (the line), 3 to 2 (the edge), 4 to 3 (white).
  const cv::Mat a = key_with_line(20, 1, 0);
  const cv::Mat art = draw_with_key_ink(one_stroke(20, 5, {along_row(20, 3), {}}), a, a, 0.0);
  for (int y = 15; y <= 25; ++y) {
    const int d = std::abs(y - 20);
    EXPECT_EQ(art.at<std::uint8_t>(y, 25), d <= 2 ? 0 : d == 3 ? 128 : 255) << y;
  }
}

TEST(KeyInk, WithoutOriginsTheStrokesAreDrawnAsTheKeysLook) {
  TracedInbetween in = one_stroke(20, 3, {});
  in.origins.clear();
  const cv::Mat a = key_with_line(20, 1, 0);
  EXPECT_EQ(cv::norm(draw_with_key_ink(in, a, a, 0.5), render_line_art(in.graph), cv::NORM_INF), 0);
}

TEST(KeyInk, AKeyOfAnotherSizeOrOriginsThatDoNotFitAreRefused) {
  const cv::Mat a = key_with_line(20, 1, 0), small(10, 10, CV_8U, cv::Scalar(255));
  EXPECT_THROW(draw_with_key_ink(one_stroke(20, 3, {along_row(20, 3), {}}), a, small, 0.5), InputError);
  std::vector<StrokeVertex> short_origin = along_row(20, 3);
  short_origin.pop_back();
  EXPECT_THROW(draw_with_key_ink(one_stroke(20, 3, {short_origin, {}}), a, a, 0.5), std::invalid_argument);
  TracedInbetween extra = one_stroke(20, 3, {along_row(20, 3), {}});
  extra.origins.push_back({});
  EXPECT_THROW(draw_with_key_ink(extra, a, a, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace celkit
