#pragma once
// The similarity of two strokes (BetweenIT Sec. 3.2): E = (E_A + E_L^2) / (L(A) + L(B))^2, with
// E_L the difference of their arc lengths and E_A the area between them once B is brought into
// endpoint alignment with A (the similarity transform taking B's ends onto A's; a translation of
// the start for closed strokes). Two strokes are similar when E < T_E = 1.
#include "celkit/tween/polyline.h"

namespace celkit::tween {

inline constexpr double kSimilarityThreshold = 1.0;  // T_E, the paper's value for all examples

// E for A against B traversed as given (reverse B first to compare the other way round).
// Both polylines need at least 2 points. The area is measured between 32 points evenly spaced
// along each, as the sum of the quadrilaterals between consecutive pairs.
double stroke_similarity(const Polyline& a, const Polyline& b);

}  // namespace celkit::tween
