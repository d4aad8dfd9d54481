#pragma once
// The per-pixel features of de Juan & Bodenheimer Sec. 3: colour alone, "RGB values ...
// in the range of [0,1]", or colour with the optical-flow vector magnitude "computed using a
// standard algorithm [LK81] from the temporally adjacent frames".
#include <algorithm>
#include <array>
#include <string>

#include <opencv2/core/mat.hpp>

namespace celkit::segment {

enum class FeatureSet { Rgb, RgbFlow };

// "rgb" or "rgb+flow", the names used on the command line and in the model file.
std::string to_string(FeatureSet features);
// Throws InputError for any other name.
FeatureSet parse_feature_set(const std::string& name);
// 3 for Rgb, 4 for RgbFlow.
int feature_count(FeatureSet features);

// The colour channels of a celkit image as RGB at the same depth: grey is replicated, alpha
// dropped. Returns the input itself (no copy) if it already has three channels.
cv::Mat to_rgb(const cv::Mat& image);

// Luminance (Rec. 601 weights) of a celkit image as CV_32F in [0,1].
cv::Mat luminance(const cv::Mat& image);

// One channel sample as a feature: its value over the depth's full scale, clamped to [0,1].
inline double unit_feature(double sample, double full_scale) { return std::clamp(sample / full_scale, 0.0, 1.0); }

// Feature vector of one pixel of an RGB image (any celkit depth): each channel divided by its
// full scale and clamped to [0,1], in double precision. Training and classification both use
// unit_feature(), so a tabulated decision reproduces the model exactly.
std::array<double, 3> rgb_feature(const cv::Mat& rgb, int x, int y);

// Magnitude of the optical flow (pixels per frame) at every pixel of `frame`: the mean of the
// Lucas-Kanade flow magnitudes towards `previous` and towards `next`; either may be null, not
// both. Returns CV_32F of the frame's size. Throws InputError if both are null or sizes differ.
cv::Mat flow_magnitude(const cv::Mat* previous, const cv::Mat& frame, const cv::Mat* next);

}  // namespace celkit::segment
