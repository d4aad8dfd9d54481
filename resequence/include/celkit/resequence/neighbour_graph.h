#pragma once
// The k-nearest-neighbour graph of a library (Isomap's neighbourhood graph, Tenenbaum et al.,
// as de Juan & Bodenheimer's [dJB04] use it): frames are nodes, and two frames are joined when
// either is among the other's nearest, weighted by their Hausdorff distance (frame pixels).
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <celkit/resequence/frame_index.h>

namespace celkit::resequence {

struct NeighbourGraph {
  std::vector<std::vector<Neighbour>> edges;  // per frame, both directions present, nearest first
  std::size_t size() const { return edges.size(); }
};

NeighbourGraph symmetric_graph(const FrameIndex& index);

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

// Shortest-path (geodesic) distances from `source` to every frame (Dijkstra), kUnreachable
// where no path leads, an edge of d px costing cost(d) (d itself without one). `predecessor`,
// if given, receives each frame's previous frame on its path (-1 for the source and the
// unreachable).
std::vector<double> geodesic_distances(const NeighbourGraph& graph, int source,
                                       std::vector<int>* predecessor = nullptr,
                                       const std::function<double(double)>& cost = {});

// Connected components: per frame its component, numbered from 0 in order of their lowest
// frame. Frames without edges are components of their own.
std::vector<int> connected_components(const NeighbourGraph& graph);

}  // namespace celkit::resequence
