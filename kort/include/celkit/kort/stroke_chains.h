#pragma once
// Stroke chains (Kort Sec. 3.1, 5.1): the outlines a drawing is made of, each a chain of one or
// more strokes joined end to end. Visible pieces are the graph's strokes; invisible pieces are
// straight segments that join strokes an occluding shape interrupts. Grouping:
//   - strokes that meet at a node are joined where the line goes on with the least change of
//     direction (the graph's own chains when it has them, else vectorize/continuation.h's);
//   - two chains that each end once, at a T-junction, on the same other chain, and face each
//     other across it, are joined by an invisible segment (an outline passing behind it);
//   - a chain whose start and end both lie on the same other chain is closed by an invisible
//     segment (a shape drawn against another, as an ear against a head).
// A chain is closed when it ends where it starts. Each chain is parametrised by arc length,
// s in [0, 1].
#include <cstdint>
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/core/polyline.h>
#include <celkit/core/stroke_graph.h>

namespace celkit::kort {

struct Chain {
  int id = 0;
  std::vector<int> strokes;        // the graph's stroke ids, in order along the chain
  Polyline points;                 // the chain's vertices, start to end (closed: last == first)
  std::vector<double> width;       // per vertex
  std::vector<int> segment_stroke; // per segment (points[i] to points[i + 1]): stroke id, -1 invisible
  std::vector<double> arc;         // cumulative arc length per vertex
  std::vector<std::uint32_t> bins; // per bin of arc length (as many as vertices), its first segment
  bool closed = false;

  double length() const { return arc.empty() ? 0 : arc.back(); }
  cv::Point2d start() const { return points.front(); }
  cv::Point2d end() const { return points.back(); }
  // At s in [0, 1] of arc length (a closed chain wraps around).
  cv::Point2d at(double s) const;
  double width_at(double s) const;
  int stroke_at(double s) const;   // -1 on an invisible segment
  // The segment index that s lies on and the fraction along it.
  std::size_t segment_at(double s, double* fraction) const;
};

struct GroupingOptions {
  double touch_px = 2.0;            // an end within this (or 0.75 of the line's width) of a chain touches it
  double max_facing_degrees = 75;   // a T-junction join: each end's onward direction within this of the gap
};

// The chains of a valid stroke graph, ids from 0: every stroke in exactly one chain.
std::vector<Chain> group_stroke_chains(const StrokeGraph& graph, const GroupingOptions& options = {});

// A chain from a polyline (tests, user drawings): visible throughout, of one width.
Chain make_chain(int id, const Polyline& points, double width = 2.0, int stroke = 0);

// The stretch of an open chain from s0 to s1 (0 <= s0 < s1 <= 1), its vertices and the strokes
// of its segments kept.
Chain chain_piece(const Chain& chain, double s0, double s1);

// The distance from p to the chain and the position s of its nearest point.
double distance_to_chain(const Chain& chain, cv::Point2d p, double* s = nullptr);

}  // namespace celkit::kort
