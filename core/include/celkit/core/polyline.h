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

// The point of the line nearest to p, as a position along it: the index of the vertex it follows
// plus the fraction of the way to the next one, from 0 to size() - 1. `distance`, if given, gets
// how far p is from it.
double nearest_position(const Polyline& line, cv::Point2d p, double* distance = nullptr);

// The stretch of the line between two positions along it (as nearest_position gives them),
// running backwards if from > to. `values`, if given, are per-vertex scalars (thickness)
// interpolated alongside into `piece_values`.
Polyline polyline_piece(const Polyline& line, double from, double to, const std::vector<double>* values = nullptr,
                        std::vector<double>* piece_values = nullptr);

// Chaikin corner cutting, `rounds` times, the two ends held: the smooth version of a stroke.
// Commutes with every similarity transform. Values per vertex are subdivided alongside.
Polyline subdivide(const Polyline& line, int rounds, std::vector<double>* values = nullptr);

}  // namespace celkit
