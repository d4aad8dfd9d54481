#pragma once
// The similarity of two strokes (BetweenIT Sec. 3.2): E = (E_A + E_L^2) / (L(A) + L(B))^2, with
// E_L the difference of their arc lengths and E_A the area between them once B is brought into
// endpoint alignment with A (the similarity transform taking B's ends onto A's; a translation of
// the start for closed strokes). Two strokes are similar when E < T_E = 1.
#include <celkit/core/polyline.h>

namespace celkit::tween {

inline constexpr double kSimilarityThreshold = 1.0;  // T_E, the paper's value for all examples
inline constexpr int kShapeSamples = 32;              // points along a stroke that E_A is measured on

// What E needs of a stroke, computed once: its arc length and kShapeSamples points evenly
// spaced along it.
struct StrokeShape {
  Polyline samples;
  double length = 0;
};
StrokeShape stroke_shape(const Polyline& line);

// E for A against B, B traversed backwards if `reversed`. The area is the sum of the
// quadrilaterals between consecutive pairs of samples.
double stroke_similarity(const StrokeShape& a, const StrokeShape& b, bool reversed = false);
double stroke_similarity(const Polyline& a, const Polyline& b);

// The proximity term celkit adds for automatic matching (the paper allows similarity measures
// that "take into account proximity"): (D / (L(A) + L(B)))^2, D the mean distance between the
// samples of A and of B as they lie, before any alignment.
double stroke_displacement(const StrokeShape& a, const StrokeShape& b, bool reversed = false);

}  // namespace celkit::tween
