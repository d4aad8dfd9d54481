#pragma once
// A drawing as a graph of strokes (BetweenIT Sec. 3.1; README.md, "File formats"): the nodes are
// the salient points where strokes meet or end, the edges are the strokes, piecewise-linear
// curves with a thickness at every vertex. Each node lists its incident strokes in
// counter-clockwise order as seen on screen. vectorize/ produces it, tween/ consumes it.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/core/polyline.h>

namespace celkit {

// What a stroke graph may hold (validate()): a drawing of at most 100 megapixels, with every
// coordinate and thickness within 1e6 px. Beyond them a file is malformed, not a drawing.
inline constexpr double kMaxStrokeCanvasPixels = 100e6;
inline constexpr double kMaxStrokeCoordinate = 1e6;

struct StrokeVertex {
  cv::Point2d position;  // pixels of the source image, x right, y down
  double thickness = 1;  // full width of the line there, pixels
};

struct Stroke {
  int id = 0;
  int from = 0, to = 0;               // node ids: points.front() is at `from`, points.back() at `to`
  std::vector<StrokeVertex> points;  // at least 2
};

struct StrokeNode {
  int id = 0;
  cv::Point2d position;
  std::vector<int> strokes;  // incident stroke ids, counter-clockwise on screen; a loop appears twice

  bool is_junction() const { return strokes.size() >= 3; }  // where strokes meet
  bool is_end() const { return strokes.size() == 1; }       // where a stroke ends free
  bool is_corner() const { return strokes.size() == 2; }    // a salient point along a line
};

// A line as the artist drew it: strokes joined end to end through the nodes where the line
// continues (vectorize/continuation.h). The strokes in order along the line, each sharing a node
// with the next; a stroke is in one chain at most. The strokes keep ending at salient points
// (BetweenIT Sec. 3.1); chains are a layer over them, which consumers may ignore.
struct StrokeChain {
  int id = 0;
  std::vector<int> strokes;
};

// How the drawing's lines look on paper, so that the graph drawn again looks like its scan
// (stroke_raster.h's render_line_art): the ink's darkness (1: black on white; a pencil or a grey
// scan less) and the blur of its edges, the standard deviation of a Gaussian (px) over the
// strokes' exact coverage (0: the 4 x 4 box filter of a renderer only).
struct LineAppearance {
  double darkness = 1.0;
  double edge_blur_px = 0.0;

  bool operator==(const LineAppearance&) const = default;
};

struct StrokeGraph {
  int width = 0, height = 0;
  LineAppearance appearance;
  std::vector<StrokeNode> nodes;
  std::vector<Stroke> strokes;
  std::vector<StrokeChain> chains;  // empty when no chains were found or given

  const StrokeNode& node(int id) const;    // throws InputError for an unknown id
  const Stroke& stroke(int id) const;      // throws InputError for an unknown id

  // Rebuilds every node's incident list from the strokes' ends and sorts it counter-clockwise on
  // screen by the direction in which each stroke leaves the node (its first segment longer than
  // a pixel, so a jagged start does not decide).
  void order_strokes_ccw();

  // Throws InputError naming the fault: duplicate or unknown ids, a stroke with fewer than 2
  // points, a non-finite or negative value, a node list that does not match the strokes' ends,
  // a chain with an unknown stroke, a stroke in two chains, or consecutive chain strokes that
  // share no node, or an appearance out of range (darkness in (0, 1], edge blur in [0, 8] px),
  // or a size or a value beyond the limits above.
  void validate() const;
};

// The direction in which `stroke` leaves its start (at_start) or its end node: towards its first
// vertex at least `reach` px away, or its far end if none is (not normalised).
cv::Point2d leaving_direction(const Stroke& stroke, bool at_start, double reach = 1.0);

// A stroke's vertices as a polyline, from its `from` end to its `to` end, and their thicknesses.
Polyline stroke_polyline(const Stroke& stroke);
std::vector<double> stroke_thickness(const Stroke& stroke);

// The empty drawing an inbetween of keys a and b at t starts from: a's size, and the two keys'
// appearance blended. Throws InputError, its message starting with `what`, for t outside [0, 1].
StrokeGraph blank_inbetween(const StrokeGraph& a, const StrokeGraph& b, double t, const std::string& what);

// The stroke-graph JSON (README.md, "File formats"):
//   {"width": W, "height": H, "nodes": [{"id", "x", "y", "strokes": [...]}],
//    "strokes": [{"id", "from", "to", "points": [[x, y, thickness], ...]}],
//    "chains": [{"id", "strokes": [...]}],   (optional)
//    "appearance": {"darkness", "edge_blur_px"}}   (optional; written when not the default)
// read_stroke_graph validates (InputError naming the file); write_stroke_graph writes atomically.
StrokeGraph read_stroke_graph(const std::filesystem::path& path);
void write_stroke_graph(const std::filesystem::path& path, const StrokeGraph& graph);

// SVG of the graph: each stroke as a filled outline of its variable width (the centreline offset
// by half the thickness on both sides, with round ends), dark on transparent, in the image's size;
// the strokes of each chain in a group <g id="line-K"> in the chain's order, so that an editor
// selects a line as the artist drew it.
std::string stroke_graph_svg(const StrokeGraph& graph);

}  // namespace celkit
