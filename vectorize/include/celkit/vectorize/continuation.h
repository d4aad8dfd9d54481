#pragma once
// Strokes joined into the lines the artist drew, by good continuation: where a line visibly goes
// on through a node - it turns little there and keeps its width - the two strokes on either side
// are one line. The graph keeps its strokes and nodes (BetweenIT Sec. 3.1's salient points); the
// lines are StrokeChains over them (core/stroke_graph.h), as Kort's rule-based matching wants
// its chains. At a node where two strokes meet (a corner the vectorizer split at, or a line
// passing a salient point) the line always goes on: nothing else meets there. At a junction the
// incident strokes are paired, straightest pair first: an X gives two lines through it, a T one
// line along its bar and the stem ending, a Y whose arms all turn sharply none.
#include <vector>

#include <celkit/core/stroke_graph.h>

namespace celkit::vectorize {

struct ContinuationOptions {
  double max_turn_degrees = 30;  // at a junction, a line goes on if it turns by at most this
  double max_width_ratio = 2.0;  // ... and its width changes by at most this factor
  double min_reach_px = 4;       // directions and widths are taken this far from the node, or
                                 // twice the line's width if that is further
};

// The chains of `graph` (every stroke in exactly one), ids from 0, in the order of their first
// stroke. `graph` must be valid; its own chains are ignored.
std::vector<StrokeChain> chain_strokes(const StrokeGraph& graph, const ContinuationOptions& options = {});

}  // namespace celkit::vectorize
