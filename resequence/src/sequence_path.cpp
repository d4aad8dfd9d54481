#include <celkit/resequence/sequence_path.h>

#include <algorithm>
#include <cmath>

namespace celkit::resequence {
namespace {

constexpr double kHoldCost = 1;

double step_cost(double jump, double max_jump) { return (jump / max_jump) * (jump / max_jump); }

// The cheapest leg from a to b (Dijkstra on the step costs), a excluded; {-1} if none.
std::vector<PathStep> cheapest_leg(const NeighbourGraph& graph, int a, int b, const PathOptions& o) {
  std::vector<int> previous;
  const std::vector<double> cost =
      geodesic_distances(graph, a, &previous, [&](double jump) { return step_cost(jump, o.max_jump); });
  std::vector<PathStep> leg;
  if (a == b) return leg;
  if (cost[b] == kUnreachable) return {{-1, 0, 0}};
  for (int v = b; v != a; v = previous[v]) {
    const auto& edges = graph.edges[previous[v]];
    const double jump = std::find_if(edges.begin(), edges.end(), [&](const Neighbour& e) { return e.frame == v; })->distance;
    leg.push_back({v, jump, o.fill ? inbetweens_needed(jump, o.max_jump) : 0});
  }
  std::reverse(leg.begin(), leg.end());
  return leg;
}

std::vector<PathStep> cheapest_walk(const NeighbourGraph& graph, const std::vector<int>& stops, const PathOptions& o) {
  std::vector<PathStep> path{{stops.front(), 0, 0}};
  for (std::size_t s = 1; s < stops.size(); ++s) {
    const std::vector<PathStep> leg = cheapest_leg(graph, stops[s - 1], stops[s], o);
    if (!leg.empty() && leg.front().frame < 0) return {};
    path.insert(path.end(), leg.begin(), leg.end());
  }
  return path;
}

// Dynamic programming over (stops reached, frame, output length): the cheapest walk of exactly
// o.frames output frames. A state's stop count rises when the walk reaches the next stop.
std::vector<PathStep> walk_of_length(const NeighbourGraph& graph, const std::vector<int>& stops, const PathOptions& o) {
  const std::size_t n = graph.size(), phases = stops.size(), length = static_cast<std::size_t>(o.frames);
  const auto at = [&](std::size_t phase, std::size_t v, std::size_t l) { return (l * phases + phase) * n + v; };
  std::vector<double> cost(length * phases * n, kUnreachable);
  struct Back {
    int phase = -1, frame = -1, length = -1;
    double jump = 0;
    int inbetweens = 0;
  };
  std::vector<Back> back(cost.size());
  cost[at(phases > 1 && stops[1] == stops[0] ? 1 : 0, stops[0], 0)] = 0;
  const auto relax = [&](std::size_t phase, std::size_t v, std::size_t l, int w, double jump, double add) {
    const int fill = o.fill ? inbetweens_needed(jump, o.max_jump) : 0;
    const std::size_t l2 = l + 1 + fill;
    if (l2 >= length) return;
    const std::size_t phase2 = phase + 1 < phases && w == stops[phase + 1] ? phase + 1 : phase;
    const double c = cost[at(phase, v, l)] + add;
    if (c < cost[at(phase2, w, l2)]) {
      cost[at(phase2, w, l2)] = c;
      back[at(phase2, w, l2)] = {static_cast<int>(phase), static_cast<int>(v), static_cast<int>(l), jump, fill};
    }
  };
  for (std::size_t l = 0; l < length; ++l)
    for (std::size_t phase = 0; phase < phases; ++phase)
      for (std::size_t v = 0; v < n; ++v) {
        if (cost[at(phase, v, l)] == kUnreachable) continue;
        relax(phase, v, l, static_cast<int>(v), 0, kHoldCost);
        for (const Neighbour& e : graph.edges[v]) relax(phase, v, l, e.frame, e.distance, step_cost(e.distance, o.max_jump));
      }
  std::size_t l = length - 1, phase = phases - 1, v = static_cast<std::size_t>(stops.back());
  if (cost[at(phase, v, l)] == kUnreachable) return {};
  std::vector<PathStep> path;
  for (;;) {
    const Back& b = back[at(phase, v, l)];
    path.push_back({static_cast<int>(v), b.jump, b.inbetweens});
    if (b.frame < 0) break;
    phase = b.phase, v = b.frame, l = b.length;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

int inbetweens_needed(double jump, double max_jump) {
  return jump > max_jump ? static_cast<int>(std::ceil(jump / max_jump - 1e-9)) - 1 : 0;
}

std::vector<PathStep> find_path(const NeighbourGraph& graph, const std::vector<int>& stops, const PathOptions& o) {
  if (stops.size() < 2 || !(o.max_jump > 0)) return {};
  return o.frames > 0 ? walk_of_length(graph, stops, o) : cheapest_walk(graph, stops, o);
}

}  // namespace celkit::resequence
