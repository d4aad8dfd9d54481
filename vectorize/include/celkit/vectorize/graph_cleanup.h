#pragma once
// Cleaning a traced skeleton graph into the graph a person would draw:
//  - merge_junctions: a plain skeleton splits an X crossing into two 3-way nodes joined by a
//    chain about w / sin(phi / 2) long (w the line width, phi the crossing angle), and a T into
//    a node off the bar's centre: such nodes are one junction. Nodes each with a line passing
//    straight through, which the chain between them crosses, are two T's (a rung between two
//    lines), however near; so are two nodes on one line, each with a stem off it to the same
//    side (strokes fanning onto a line: a crossing's lines leave on either side);
//  - prune_spurs: a chain from a branch node to a free end that stays within the junction's
//    inscribed disc is a thinning artefact of a thick line's corner or bump, not a stroke;
//  - resolve_cusps: a sharp V of thick lines thins to a Y, its arms meeting a few pixels short
//    of the tip and one chain running on from there to the tip: a cusp of one line, with no
//    junction and no end there. The tail goes, and both arms are carried along it to the tip;
//  - close_gaps: two free ends a few pixels apart, facing each other, are one broken line;
//  - dissolve_passing_nodes: a node where exactly two chains meet is no node (it joins them),
//    unless it is a sharp corner (the fitting step marks those).
#include <opencv2/core/mat.hpp>

#include <celkit/vectorize/line_width.h>
#include <celkit/vectorize/pixel_graph.h>

namespace celkit::vectorize {

struct CleanupOptions {
  double junction_merge_widths = 1.5;  // merge branch nodes closer than this many w / sin(phi / 2)
  double spur_radii = 1.5;             // prune end chains shorter than this many junction radii ...
  double spur_min_px = 1.5;            // ... or than this many pixels
  double gap_px = 4.0;                 // close gaps between free ends up to this long
  double overshoot_px = 0;             // prune end chains from a junction up to this long (rough keys)
  double cusp_degrees = 45;            // a V whose arms leave at less than this may be a cusp
  bool keep_rungs = true;              // two lines passing straight through nodes a rung apart stay apart
};

void merge_junctions(PixelGraph& graph, const LineWidth& width, const CleanupOptions& options);
void prune_spurs(PixelGraph& graph, const LineWidth& width, const CleanupOptions& options);
void resolve_cusps(PixelGraph& graph, const LineWidth& width, const CleanupOptions& options);
void close_gaps(PixelGraph& graph, const CleanupOptions& options);
void dissolve_passing_nodes(PixelGraph& graph);

}  // namespace celkit::vectorize
