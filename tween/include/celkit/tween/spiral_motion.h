#pragma once
// Stroke motion along logarithmic spirals (BetweenIT Sec. 3.4.1). An endpoint moving from A0 to
// A1 turns by alpha and scales by rho about a fixed point F: A_t = F + r(t alpha) s(rho^t) (A0 - F)
// (eq. 3, the rotation taken part way as well). alpha and rho are the arc-length-weighted
// averages over the strokes incident on the endpoint (eq. 1); F solves F A1 = r(alpha) s(rho) F A0
// (eq. 2). A (near-)pure translation has F at infinity and moves linearly.
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/core/polyline.h>

namespace celkit::tween {

// One stroke incident on the endpoint: where its other end is in each key (for a closed stroke,
// its middle vertex), and its arc length in each key (the weight of eq. 1 is their sum over the
// sum of all).
struct IncidentStroke {
  cv::Point2d other_start, other_end;  // B_0^i, B_1^i
  double length_start = 0, length_end = 0;
};

struct SpiralMotion {
  cv::Point2d start, end;  // A0, A1
  cv::Point2d centre;      // F
  double angle = 0;        // alpha, radians (positive turns x towards y: clockwise on screen)
  double scale = 1;        // rho
  bool linear = true;      // pure translation: A0 + t (A1 - A0)
  Polyline path;           // a guide trajectory from A0 to A1 (Sec. 4), followed by arc length if set

  cv::Point2d at(double t) const;
};

// |1 - rho e^(i alpha)| below this is treated as a pure translation.
inline constexpr double kTranslationTolerance = 1e-6;

// Steps 1-4 of Sec. 3.4.1. Incident strokes whose other end coincides with the endpoint (a loop)
// have no direction and are left out; with none left the motion is linear.
SpiralMotion spiral_motion(cv::Point2d start, cv::Point2d end, const std::vector<IncidentStroke>& incident);

// A guide stroke retrofit to the end constraints (Sec. 4, trajectory drawing): the similarity
// taking the guide's first point to `start` and its last to `end`, applied to every point.
Polyline retrofit_trajectory(const Polyline& guide, cv::Point2d start, cv::Point2d end);

}  // namespace celkit::tween
