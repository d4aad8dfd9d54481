#pragma once
// Gate weave: a film transfer (or a loose peg bar) jitters every frame as a whole by a pixel or
// two, independently from frame to frame, on top of the character's own smooth motion. A frame
// remade from its two good neighbours (de Juan & Bodenheimer Sec. 1, "restoring damaged
// sequences") inherits the blend of their two jitters; the place it belongs is on the motion that
// the good frames around it trace, where the jitter averages out.
//
// Positions are the silhouette's translation against one reference frame (phase correlation of
// the masks); the motion is a straight line per axis, fitted by least squares to the good frames
// around the hole. How many: the more frames, the more of their jitter averages out, but over a
// curving motion the line's chord is off by the curve. So the line is fitted to the nearest
// kWeaveSide frames on each side, then to one more on each side at a time while Lepski's rule
// holds: the wider line's value at the hole stays within two standard deviations (the jitter's,
// measured on the nearest frames, through the line's leverage there) of every narrower line's.
// A bias that the wider frames bring in shows as a drift out of those bounds. A slow motion (the
// kid's breathing) takes every frame it is given; an accelerating one stays near the hole.
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace celkit::resequence {

// Where `mask`'s silhouette stands against `reference`'s (both CV_8U, nonzero inside, one size):
// the translation d, in pixels, with mask(x + d) ~ reference(x). Zero if either is empty.
cv::Point2d silhouette_offset(const cv::Mat& reference, const cv::Mat& mask);

struct FramePosition {
  int frame = 0;          // the frame's place in the sequence
  cv::Point2d position;   // its silhouette's offset, pixels
};

// Jitter smaller than this is not taken for weave. The kid's clean frames scatter by 0.01-0.02 px
// about a quadratic through them (what phase correlation resolves), its scans by 1.9-2.2 px; a
// shift of 0.02 px alone costs a clean repair 0.08 dB, by resampling.
constexpr double kMinWeavePx = 0.25;

// Frames on each side of the hole that the weave is judged on and the window starts from.
constexpr int kWeaveSide = 4;

struct WeaveEstimate {
  cv::Point2d shift;    // the move onto the motion; zero when no weave is seen
  double weave_px = 0;  // rms scatter about a quadratic of the kWeaveSide nearest frames a side, pixels
  int frames = 0;       // the frames the line was fitted to (0 when no move was made)
};

// The shift that moves a frame remade at sequence place k between frames a and b from the blend
// of their places, (1 - t) pos(a) + t pos(b) with t = (k - a) / (b - a), onto the least-squares
// line at k through the frames of `around` (which holds a and b) nearest k: the kWeaveSide
// nearest on each side (fewer where there are fewer), widened as far as Lepski's rule above allows.
//
// Frames far off the line through the others (more than 3 robust deviations and 1 px: a frame
// segmented in part, say) are left out first; a and b never are. Then only when the frames show
// weave: jitter that no smooth motion explains, the scatter about a quadratic through the
// kWeaveSide nearest frames a side (which a curved motion fits, and frame-to-frame jitter does
// not) of kMinWeavePx or more. Zero with fewer than four frames left, or when a or b is not among
// them. Throws InputError if a frame appears twice.
WeaveEstimate weave_correction(const std::vector<FramePosition>& around, int a, int b, double k);

}  // namespace celkit::resequence
