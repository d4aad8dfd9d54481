#pragma once
// Exposure and colour flicker (film transfers vary the exposure and the colour balance frame to
// frame): a frame's channels brought to the training frames' level before the colour SVM reads
// them. Each channel gets the affine map that gives it the reference's mean and standard
// deviation. A shot's framing changes slowly, so whole-frame statistics follow the flicker; a
// frame whose content changes a lot (a cut, a character filling the frame) is mapped less well.
#include <array>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace celkit::segment {

// Per-channel mean and standard deviation of an RGB image, in unit range (value / full scale).
struct ChannelStats {
  std::array<double, 3> mean{0, 0, 0}, deviation{0, 0, 0};
};

// Of an RGB image of any celkit depth (every 4th pixel of every 4th row).
ChannelStats channel_stats(const cv::Mat& rgb);

// The mean of several frames' statistics: the reference a model keeps.
ChannelStats mean_stats(const std::vector<ChannelStats>& frames);

// `rgb` with each channel mapped affinely from its own statistics onto `reference`'s, clamped to
// the depth's range (same size and depth; 8-bit through a lookup table). The gain stays within
// [0.8, 1.25] and the offset within 0.1 of full scale, so a frame unlike the training frames (a
// cut, a blank frame) is not remapped wholesale; a flat channel is left as it is.
cv::Mat match_exposure(const cv::Mat& rgb, const ChannelStats& reference);

}  // namespace celkit::segment
