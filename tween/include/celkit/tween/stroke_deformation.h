#pragma once
// Stroke deformation (BetweenIT Sec. 3.4.2), the three steps after the endpoints have moved:
//   intrinsic_interpolation  edge lengths, vertex (turning) angles and thicknesses interpolated
//                            linearly, angles the short way round (Sederberg et al. 1993), the
//                            curve built from A_t; it ends at some I_t;
//   curve_fit                rotated and scaled about A_t so that its end lands on B_t;
//   tangent_warp             the twister warp of eq. (4), so that the end tangents take the
//                            directions interpolated between the keys' (polar, linear in angle).
// Closed form, no iteration. Both keys' strokes have the same vertex count (Sec. 3.3).
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/core/polyline.h>

namespace celkit::tween {

// The angle of the segment from p to q, radians, and a - b wrapped to (-pi, pi].
double direction(cv::Point2d p, cv::Point2d q);
double angle_difference(double a, double b);

// The curve with a's and b's intrinsic description mixed at t, starting at `start`. Its first
// edge points along a's first edge turned by t times the turn from a's to b's first edge.
Polyline intrinsic_interpolation(const Polyline& a, const Polyline& b, double t, cv::Point2d start);

// The curve turned and scaled about its first point (A_t) so that its last point is `end` (B_t).
Polyline curve_fit(const Polyline& curve, cv::Point2d end);

// The same for a closed stroke, whose ends are one node: turned and scaled about its first
// point so that its middle vertex lands on `middle`, then the gap left between its last point
// and its first spread along its arc length, so it closes.
Polyline closed_curve_fit(const Polyline& curve, cv::Point2d middle);

// The twister warp: each vertex P at arc length L_P of L goes to P_A + (P_B - P), P_A being P
// turned about the first point by a cos^2(pi L_P / 2L) and P_B turned about the last point by
// b sin^2(pi L_P / 2L), with a and b the turns that bring the end tangents (first and last edge
// directions) to `start_direction` and `end_direction`. The ends stay where they are.
Polyline tangent_warp(const Polyline& curve, double start_direction, double end_direction);

// The three steps on one pair of corresponding strokes (equal vertex counts, b oriented like a)
// whose ends have moved to `start` and `end` at t: the stroke at t, its end tangents
// interpolated between the keys'.
Polyline deform_stroke(const Polyline& a, const Polyline& b, double t, cv::Point2d start, cv::Point2d end);

// The same for a closed pair, whose ends are one node that moves from `node_a` to `node_b` and is
// at `node` at t: the middle vertex turns and scales about the node along its own spiral, from
// where it is in key A to where it is in key B.
Polyline deform_closed_stroke(const Polyline& a, const Polyline& b, double t, cv::Point2d node, cv::Point2d node_a,
                              cv::Point2d node_b);

}  // namespace celkit::tween
