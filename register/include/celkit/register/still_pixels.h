#pragma once
// Where nothing moved between the keys, or it moved by under a pixel, the inbetween there is the
// keys' cross-dissolve. The paper's inbetween (de Juan & Bodenheimer Sec. 4) rebuilds every
// pixel: its contour comes from a smooth implicit surface, its texture from a smooth
// registration read with bilinear interpolation, so an edge that did not move comes out moved by
// a fraction of a pixel and with another profile, and a line that moved by a fraction of a pixel
// comes out blurred. Optical flow, which is zero or nearly so there, keeps them. This step gives
// the inbetween the same: the keys are blended in where nothing moved.
//
// A pixel is still when the keys agree there, or when the registration moves it by under
// kStillMotionPx both ways and each key lies within the other's range over the 3 x 3
// neighbourhood (the same image moved by under a pixel); and when, besides, the inbetween's
// pixel lies within the keys' range there. Agreement alone is not enough: a hand that passes
// between the keys' positions crosses pixels that show the same background, or the same coat, in
// both keys, and the inbetween puts the hand there, out of that range.
//
// Images are CV_32FC4 RGBA premultiplied by alpha, values in [0, 1], all of one size.
#include <opencv2/core/mat.hpp>

namespace celkit::registration {

// Keys agree, or lie in each other's range, and the inbetween in theirs, within this in every
// channel (4 levels of 255: the rounding and compression of a clean digital key). Scans differ by
// their grain everywhere, so for them nothing is still.
constexpr float kStillTolerance = 4.0f / 255;

// A pixel the registration moves by less than this, both ways, may have moved within the 3 x 3
// range: one pixel, the range's own reach.
constexpr double kStillMotionPx = 1;

// The keys' weight goes from 0 to 1 over this many pixels into a still region, so that the
// keys' pixels meet the inbetween's without a seam where the motion begins.
constexpr double kStillRampPx = 3;

struct StillPixels {
  cv::Mat key_a, key_b;  // premultiplied
  cv::Mat still_keys;    // CV_8U, 1 where the keys agree or lie in each other's range and moved little
  // The range the inbetween must lie in: over each 3 x 3 neighbourhood, the keys' mean's least
  // and greatest values where they agree, both keys' where they moved by under a pixel.
  cv::Mat low, high;
};

// `slow` (CV_8U, the keys' size, optional): 1 where the registration moves a pixel by under
// kStillMotionPx both ways; without it only agreeing keys are still. Throws NumericError unless
// both keys are premultiplied RGBA of one size.
StillPixels still_pixels(const cv::Mat& key_a, const cv::Mat& key_b, const cv::Mat& slow = {});

// The keys' weight at each pixel of `inbetween` (CV_32F in [0, 1]): 0 where the pixel is not
// still, rising with the distance to the nearest pixel that is not, 1 from kStillRampPx on.
cv::Mat still_weight(const StillPixels& still, const cv::Mat& inbetween);

// `inbetween` at t (premultiplied, the keys' size) with the keys' cross-dissolve at t blended in
// by still_weight, in place.
void keep_still_pixels(const StillPixels& still, double t, cv::Mat& inbetween);

}  // namespace celkit::registration
