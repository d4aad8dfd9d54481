#include <celkit/resequence/neighbour_graph.h>

#include <algorithm>
#include <functional>
#include <queue>
#include <utility>

namespace celkit::resequence {

NeighbourGraph symmetric_graph(const FrameIndex& index) {
  NeighbourGraph graph;
  graph.edges.resize(index.neighbours.size());
  for (std::size_t i = 0; i < index.neighbours.size(); ++i) {
    for (const Neighbour& n : index.neighbours[i]) {
      graph.edges[i].push_back(n);
      graph.edges[n.frame].push_back({static_cast<int>(i), n.distance});
    }
  }
  for (auto& edges : graph.edges) {
    std::sort(edges.begin(), edges.end(), [](const Neighbour& a, const Neighbour& b) {
      return a.frame < b.frame || (a.frame == b.frame && a.distance < b.distance);
    });
    edges.erase(std::unique(edges.begin(), edges.end(), [](const Neighbour& a, const Neighbour& b) { return a.frame == b.frame; }),
                edges.end());
    std::sort(edges.begin(), edges.end(), [](const Neighbour& a, const Neighbour& b) {
      return a.distance < b.distance || (a.distance == b.distance && a.frame < b.frame);
    });
  }
  return graph;
}

std::vector<double> geodesic_distances(const NeighbourGraph& graph, int source, std::vector<int>* predecessor,
                                       const std::function<double(double)>& cost) {
  std::vector<double> distance(graph.size(), kUnreachable);
  if (predecessor) predecessor->assign(graph.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  distance[source] = 0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v]) continue;
    for (const Neighbour& e : graph.edges[v]) {
      const double through = d + (cost ? cost(e.distance) : e.distance);
      if (through < distance[e.frame]) {
        distance[e.frame] = through;
        if (predecessor) (*predecessor)[e.frame] = v;
        queue.push({through, e.frame});
      }
    }
  }
  return distance;
}

std::vector<int> connected_components(const NeighbourGraph& graph) {
  std::vector<int> component(graph.size(), -1);
  int next = 0;
  for (std::size_t start = 0; start < graph.size(); ++start) {
    if (component[start] >= 0) continue;
    std::vector<int> stack{static_cast<int>(start)};
    component[start] = next;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (const Neighbour& e : graph.edges[v]) {
        if (component[e.frame] < 0) {
          component[e.frame] = next;
          stack.push_back(e.frame);
        }
      }
    }
    ++next;
  }
  return component;
}

}  // namespace celkit::resequence
