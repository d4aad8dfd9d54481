#pragma once
// Where the two keys are the same image, nothing moved, and the inbetween there is the keys at
// every t. The paper's inbetween (de Juan & Bodenheimer Sec. 4) rebuilds every pixel: its
// contour comes from a smooth implicit surface, its texture from a smooth registration, so an
// edge that did not move between the keys comes out moved by a fraction of a pixel and with
// another profile. Optical flow, which is zero there, keeps it exactly. This step gives the
// inbetween the same: the keys are blended in where nothing moved.
//
// A pixel is still when the keys agree there and the inbetween shows nothing there but that
// image moved by under a pixel: each of its channels lies within the keys' range over the 3 x 3
// neighbourhood. Agreement alone is not enough: a hand that passes between the keys' positions
// crosses pixels that show the same background, or the same coat, in both keys, and the
// inbetween puts the hand there, out of that range.
//
// Images are CV_32FC4 RGBA premultiplied by alpha, values in [0, 1], all of one size.
#include <opencv2/core/mat.hpp>

namespace celkit::registration {

// Keys agree, and the inbetween lies in their range, within this in every channel (4 levels of
// 255: the rounding and compression of a clean digital key). Scans differ by their grain
// everywhere, so for them nothing is still.
constexpr float kStillTolerance = 4.0f / 255;

// The keys' weight goes from 0 to 1 over this many pixels into a still region, so that the
// keys' pixels meet the inbetween's without a seam where the motion begins.
constexpr double kStillRampPx = 3;

struct StillPixels {
  cv::Mat keys;   // the keys' mean, premultiplied
  cv::Mat agree;  // CV_8U, 1 where the keys agree
  cv::Mat low, high;  // the keys' mean's least and greatest values over each 3 x 3 neighbourhood
};

// Throws NumericError unless both keys are premultiplied RGBA of one size.
StillPixels still_pixels(const cv::Mat& key_a, const cv::Mat& key_b);

// The keys' weight at each pixel of `inbetween` (CV_32F in [0, 1]): 0 where the pixel is not
// still, rising with the distance to the nearest pixel that is not, 1 from kStillRampPx on.
cv::Mat still_weight(const StillPixels& still, const cv::Mat& inbetween);

// `inbetween` (premultiplied, the keys' size) with the keys blended in by still_weight, in place.
void keep_still_pixels(const StillPixels& still, cv::Mat& inbetween);

}  // namespace celkit::registration
