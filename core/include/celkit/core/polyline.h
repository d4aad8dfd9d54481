#pragma once
// Polylines as celkit's stages share them (tween's stroke interpolation, vectorize, the scores): arc length, uniform resampling, the smooth
// (subdivided) version of BetweenIT Sec. 3.3. Points in pixels, y down.
#include <vector>

#include <opencv2/core/types.hpp>

namespace celkit {

using Polyline = std::vector<cv::Point2d>;

double arc_length(const Polyline& line);

// Cumulative arc length at every vertex (0 at the first).
std::vector<double> arc_lengths(const Polyline& line);

// `count` >= 2 points evenly spaced in arc length along the line, both ends kept. `values`, if
// given, are per-vertex scalars (thickness) resampled alongside into `resampled_values`.
Polyline resample(const Polyline& line, int count, const std::vector<double>* values = nullptr,
                  std::vector<double>* resampled_values = nullptr);

// The angle between two directions, radians in [0, pi] (pi / 2 if either is zero).
double angle_between(cv::Point2d a, cv::Point2d b);

// Chaikin corner cutting, `rounds` times, the two ends held: the smooth version of a stroke.
// Commutes with every similarity transform. Values per vertex are subdivided alongside.
Polyline subdivide(const Polyline& line, int rounds, std::vector<double>* values = nullptr);

}  // namespace celkit
