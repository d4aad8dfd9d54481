#pragma once
// Aligning a layer's two keys before the implicit surface is fitted, and undoing it after
// (de Juan & Bodenheimer Sec. 4.2): by the layers' centroids by default, or by a rigid motion
// from iterative closest points (Besl & McKay 1992) seeded by the centroids, or fitted to
// feature-point pairs the user picked on both keys.
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <celkit/contour/boundary_trace.h>

namespace celkit::contour {

// A rigid motion from key A to key B: q = R(angle) (p - pivot) + pivot + shift, where the pivot
// is key A's centroid. At time t the motion is taken part way, R(t angle) and t shift.
struct RigidMotion {
  cv::Point2d pivot;
  double angle = 0;  // radians, counter-clockwise on screen is negative (y points down)
  cv::Point2d shift;

  cv::Point2d at(double t, cv::Point2d p) const;          // A frame -> the frame at time t
  cv::Point2d inverse_at(double t, cv::Point2d q) const;  // the frame at time t -> A frame
  cv::Matx23d matrix_at(double t) const;                  // at(t, .) as an affine matrix
};

// v turned by `angle` radians from x towards y: clockwise on screen, since y points down.
cv::Point2d rotate(double angle, cv::Point2d v);

// Centroid of a CV_8U mask (nonzero = inside). Throws InputError if the mask is empty.
cv::Point2d mask_centroid(const cv::Mat& mask);

// The translation between the masks' centroids.
RigidMotion centroid_alignment(const cv::Mat& mask_a, const cv::Mat& mask_b);

// The least-squares rigid motion taking each a[i] to b[i] (closed form, 2-D Procrustes), with
// the pivot given. Throws InputError for fewer than 2 pairs or different counts.
RigidMotion fit_rigid_motion(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b, cv::Point2d pivot);

// IoU of mask A and mask B carried back into A's frame by the inverse of `motion`.
double aligned_overlap(const cv::Mat& mask_a, const cv::Mat& mask_b, const RigidMotion& motion);

// Iterative closest points between the two keys' contours, from `start`. Pairs further apart
// than 3 times the median are left out of each step (trimmed ICP), so parts present in one key
// only do not drag the fit.
RigidMotion icp_alignment(const std::vector<Boundary>& a, const std::vector<Boundary>& b, RigidMotion start);

}  // namespace celkit::contour
