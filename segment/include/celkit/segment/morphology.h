#pragma once
// Mask clean-up after classification (de Juan & Bodenheimer Sec. 3): "each 8-connected region in
// the mask is labeled ... The region with the largest area, or larger than a preset value (e.g.,
// 10,000 pixels), is likely to be the character, so [it] is kept ... while all others are
// removed. Finally, any remaining 4-connected [background] pixels identified as holes are
// automatically flood-filled", with the option of keeping real holes (a hand making a circle).
#include <opencv2/core/mat.hpp>

namespace celkit::segment {

// The paper's preset, 10,000 pixels of a 720x480 frame, as a fraction of the frame's area.
inline constexpr double kDefaultMinAreaFraction = 10000.0 / (720.0 * 480.0);

struct MorphologyOptions {
  bool largest_only = false;   // keep the largest region only; else also every region >= min_area
  double min_area = -1;        // pixels; < 0 means kDefaultMinAreaFraction of the frame's area
  double keep_holes_above = -1;  // holes of more pixels than this stay open; < 0 fills every hole
};

struct MorphologyReport {
  int regions = 0;                 // 8-connected regions in the classified mask
  int regions_removed = 0;
  long removed_area = 0;           // pixels removed with those regions
  long largest_removed_area = 0;   // the largest region removed, pixels
  int holes_filled = 0;            // 4-connected background components enclosed by the mask
  long filled_area = 0;
  int holes_kept = 0;              // holes above keep_holes_above, left open
};

// Stage 1: region selection. `mask` CV_8U, nonzero = character; returns 0/255.
cv::Mat keep_regions(const cv::Mat& mask, const MorphologyOptions& options, MorphologyReport* report = nullptr);

// Stage 2: hole filling. Background components (4-connected) not touching the frame border
// are holes; each is filled unless larger than options.keep_holes_above. Returns 0/255.
cv::Mat fill_holes(const cv::Mat& mask, const MorphologyOptions& options, MorphologyReport* report = nullptr);

// Both stages in order.
cv::Mat clean_mask(const cv::Mat& mask, const MorphologyOptions& options = {}, MorphologyReport* report = nullptr);

// The region-size threshold in pixels that `options` gives for a frame of `area` pixels.
double min_region_area(const MorphologyOptions& options, double area);

}  // namespace celkit::segment
