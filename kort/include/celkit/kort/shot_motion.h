#pragma once
// How far a shot's lines move, to measure Kort's translation cost in (Sec. 5.4.2 weighs
// translation "relative to the enclosing stroke chain's or canvas' centroid" but gives it no
// unit). Key A's ink is carried into key B by the two drawings' frames (chain_graph.h), and every
// pixel of it is scored by its distance to B's nearest ink, and B's to A's carried back. What
// the frames cannot explain (an arm that swings, a car that bends) is left as that residual:
// nearly 0 for a held drawing redrawn, tens of pixels for a big deformation. A quantile of the
// residual is a length that most of the shot's lines move less than.
#include <celkit/kort/chain_graph.h>

namespace celkit::kort {

// The `quantile` (in [0, 1]) of the residual distances both ways, px; 0 if a key has no ink.
double residual_motion(const ChainGraph& a, const ChainGraph& b, double quantile);

}  // namespace celkit::kort
