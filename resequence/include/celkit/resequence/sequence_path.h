#pragma once
// A re-sequenced path through the library (de Juan & Bodenheimer Sec. 4, after their [dJB04]):
// from a start frame through waypoints to an end frame along the neighbour graph, the walk
// that looks smoothest. A step of d frame pixels costs (d / max_jump)^2, so many small steps
// beat one large one and a step at the threshold costs 1. A step above the threshold is a
// visual discontinuity; when it is to be filled, it needs ceil(d / max_jump) - 1 inbetweens.
//
// Without a target length the path is the cheapest walk (Dijkstra, leg by leg). With one, it is
// the cheapest walk whose output, inbetweens included, has that many frames (dynamic programming
// over the output length, so it may loop through the library or hold a frame; a hold costs 1).
#include <vector>

#include <celkit/resequence/neighbour_graph.h>

namespace celkit::resequence {

// The walk of a given length holds (stops x frames x length) states of 32 bytes: at most this
// many are planned.
inline constexpr double kMaxWalkStates = 5e7;

struct PathOptions {
  double max_jump = 0;  // frame pixels; > 0
  bool fill = true;     // count the inbetweens a jump above max_jump needs in the length
  int frames = 0;       // output length, inbetweens included; 0 = the cheapest walk of any length
};

struct PathStep {
  int frame = 0;
  double jump = 0;   // index distance from the previous step's frame (0 for the first, and a hold)
  int inbetweens = 0;  // planned before this frame (0 without fill)
};

// Inbetweens a jump of d px needs so no step exceeds max_jump.
int inbetweens_needed(double jump, double max_jump);

// `stops`: the start, the waypoints in order, the end. An empty path if no walk connects them
// (or, with a target length, none reaches it).
std::vector<PathStep> find_path(const NeighbourGraph& graph, const std::vector<int>& stops, const PathOptions& options);

}  // namespace celkit::resequence
