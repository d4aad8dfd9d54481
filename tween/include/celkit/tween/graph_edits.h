#pragma once
// Edits to a key's stroke graph that BetweenIT's guidance makes (Sec. 4): a salient point that
// splits a stroke, an occlusion stroke drawn through the drawing and split where it crosses it,
// and joining two graphs into one drawing.
#include <vector>

#include <celkit/core/polyline.h>
#include <celkit/core/stroke_graph.h>

namespace celkit::tween {

inline constexpr double kSalientReach = 10.0;  // px: a salient point must lie this close to a stroke
inline constexpr double kSnapToNode = 3.0;     // px: an occlusion stroke's end this close joins the node

// Splits the stroke nearest `point` at its vertex nearest `point` (not an end vertex) into two,
// meeting at a new node; the first part keeps the stroke's id. Returns the new node's id.
// Throws InputError if no interior vertex lies within kSalientReach.
int split_stroke(StrokeGraph& graph, cv::Point2d point);

// Adds the polyline as strokes: its ends join a node within kSnapToNode (else become new ends),
// and it is cut at every crossing with the graph's strokes (which stay whole: the occluded line
// passes behind them). `visible` gives each piece's visibility in order; pieces past its end
// alternate, the first hidden. The pieces take the drawing's median line width. Returns the
// ids of the hidden pieces.
std::vector<int> add_occlusion_stroke(StrokeGraph& graph, const Polyline& points, const std::vector<bool>& visible);

// b's nodes and strokes added to a with their ids shifted past a's.
StrokeGraph merge_graphs(const StrokeGraph& a, const StrokeGraph& b);

}  // namespace celkit::tween
