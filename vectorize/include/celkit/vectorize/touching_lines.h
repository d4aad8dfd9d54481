#pragma once
// Lines that touch without crossing, told from lines that cross: a cleanup step of the traced
// skeleton graph, beside graph_cleanup.h's. Two lines whose inks touch side by side (two rings,
// arcs that kiss) thin to a four-way node, as two lines crossing at a narrow angle do. Where the
// node's arms pair up straight both ways, crossing and not, and the ink there is two lines
// thick (a crossing's inks overlap: one line thick), each line keeps to its own side and goes on
// through a node of its own (then no node, once dissolve_passing_nodes has run).
#include <celkit/vectorize/line_width.h>
#include <celkit/vectorize/pixel_graph.h>

namespace celkit::vectorize {

// `line_width`: the drawing's typical width (consolidation.h's typical_line_width). Run after
// merge_junctions and before dissolve_passing_nodes.
void separate_touching_lines(PixelGraph& graph, const LineWidth& width, double line_width);

}  // namespace celkit::vectorize
