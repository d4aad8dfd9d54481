#pragma once
// The rigid pre-alignment before the elastic registration (de Juan & Bodenheimer Sec. 4.3:
// "compensates for any artifacts due to rotation or translation"): a rotation and translation
// that maximise the enhanced correlation coefficient of the two luminances (Evangelidis &
// Psarakis 2008, OpenCV's findTransformECC), started from no motion and from the translation
// between the images' ink centroids. ECC runs on images shrunk to 256 px; the candidate with the
// smallest squared difference at full resolution wins (no motion included, so the pre-alignment
// never makes a pair worse).
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace celkit::registration {

struct RigidAlignment {
  cv::Matx23d destination_to_source = cv::Matx23d(1, 0, 0, 0, 1, 0);  // pixels
  cv::Point2d pivot;  // the destination's ink centroid: the turning point when interpolated
};

// Single-channel CV_32F luminance in [0, 1] (ink dark), one size.
RigidAlignment rigid_prealignment(const cv::Mat& source, const cv::Mat& destination);

}  // namespace celkit::registration
