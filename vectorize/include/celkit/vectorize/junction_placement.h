#pragma once
// Where a stem meets the line it ends on (BetweenIT Sec. 3.1's junctions as salient points of the
// drawing, not of its skeleton). Near a junction the ink of its branches merges, and a thinning
// skeleton bends into the merged ink. Where a stem of width w meets a straight bar at an acute
// angle alpha, the medial axis branches at the centre of the largest disc that touches the
// bar's far edge and the two corners where the stem's edges meet the bar's near edge: that
// centre lies (w / 2) cot(alpha) along the bar from the point where the centrelines cross,
// towards the acute side, and w / (8 sin^2 alpha) off the bar's centreline towards the stem. For
// lines 4 px wide meeting at 30 degrees that is 3.5 px along and 2 px off: outside the 3 px at
// which junctions are scored. A perpendicular T's branch point is where the lines cross.
//
// So at each T of the chained graph (a node of three strokes, two of them one line through it,
// vectorize/continuation.h), the node moves onto the bar's centreline read beyond the merged
// zone (straight across it) and (w / 2) cot(alpha) along it, away from the acute side, with
// alpha read from the stem's straight line beyond the zone. Only the strokes' ends move: the
// chains, the strokes and their order stay, so the chain layer's consumers see the same drawing.
//
// A stem that meets its bar at under 25 degrees stays where it was traced. Its ink runs along the
// bar's for w / sin(alpha), over two widths, before it parts, and the node it thins to lies at
// that parting, which is where a person puts such a junction; the slide to the centrelines'
// crossing, (w / 2) cot(alpha), is then more than a width. On the six jostc clean keys, of the
// five such stems moved that lay near a true junction, four went 2.7-7.2 px further from it.
#include <celkit/core/stroke_graph.h>

namespace celkit::vectorize {

struct JunctionPlacement {
  double zone_widths = 1.5;           // the merged zone: this many line widths from the node ...
  double fit_widths = 2.5;            // ... beyond which each line is read over this many
  double max_residual_widths = 0.25;  // a stem that bends more than this in its fit is not straight
  double max_bar_turn_degrees = 30;   // a bar that turns more than this at the node makes a Y
  double min_angle_degrees = 25;      // a stem closer to the bar than this is left as traced ...
  double max_slide_widths = 2.0;      // ... and so is a node that would move more than this
};

// Moves each T-junction of `graph` (its chains set) to where its stem's and its bar's
// centrelines cross, as above. Its three strokes' end vertices go with it; the bar's vertices it
// passes are dropped; the vertices left within the merged zone take the width of the first beyond
// it, where narrower (their width was measured on the merged ink).
void place_t_junctions(StrokeGraph& graph, const JunctionPlacement& options = {});

}  // namespace celkit::vectorize
