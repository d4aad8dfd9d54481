#pragma once
// Binarising scanned or photographed line art: which pixels are ink.
// Ink is dark against its paper in at least one channel (so coloured ink counts): the lightness
// is the smallest channel, composited over white where there is alpha. Uneven light and paper
// tone are divided out by an estimate of the paper (a grey closing, which removes lines thinner
// than its window, then a blur); what remains is thresholded by Otsu's method, but never below a
// contrast of kMinInkContrast, so blank paper gives no ink at all.
#include <opencv2/core/mat.hpp>

namespace celkit::vectorize {

inline constexpr double kMinInkContrast = 0.25;  // ink is at least 25 % darker than its paper

// The contrast against the paper (CV_32F): 0 on paper, towards 1 for black ink, negative where
// the image is lighter than its paper. Throws InputError as ink_mask() does.
cv::Mat ink_contrast(const cv::Mat& image);

// CV_8U 0/255: the contrast above the threshold (Otsu's, at least kMinInkContrast).
cv::Mat threshold_ink(const cv::Mat& contrast);

// threshold_ink(ink_contrast(image)). Throws InputError if the paper itself is dark
// (a black or mostly-ink image, whose estimated paper is darker than 25 % of white over half of
// the image): that is not line art.
cv::Mat ink_mask(const cv::Mat& image);

}  // namespace celkit::vectorize
