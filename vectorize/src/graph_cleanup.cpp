#include <celkit/vectorize/graph_cleanup.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <opencv2/imgproc.hpp>

#include <celkit/core/median.h>
#include <celkit/core/polyline.h>

namespace celkit::vectorize {
namespace {

constexpr double kContinuation = 25 * CV_PI / 180;  // a line continues if it turns less than this
// A rung crosses the lines it joins at this much or more. Where lines converge at a narrow angle,
// the short chain between their nodes runs along them instead, inside their merged ink.
constexpr double kRungAcross = 45 * CV_PI / 180;
// Two stems on one bar leave it at this much or more, on the same side (a fan of strokes ending on
// a line). A crossing split in two nodes leaves its two lines on either side of the chain between.
constexpr double kStemAcross = 30 * CV_PI / 180;

// The median width of a chain, over its middle half (its ends sit in the junctions).
double chain_width(const PixelChain& c, const LineWidth& width) {
  const auto w = width.along(c.pixels);
  std::vector<double> middle(w.begin() + static_cast<long>(w.size() / 4), w.end() - static_cast<long>(w.size() / 4));
  return middle.empty() ? 0 : upper_median(std::move(middle));
}

// The chain's pixels oriented to start at `node`.
std::vector<cv::Point> from_node(const PixelChain& c, int node) {
  std::vector<cv::Point> p = c.pixels;
  if (c.from != node) std::reverse(p.begin(), p.end());
  return p;
}

// The direction in which a chain leaves `node`, taken `reach` pixels along it.
cv::Point2d leaving(const PixelChain& c, int node, double reach) { return chain_leaving(c, c.from == node, reach); }

// Each node's chains (alive or not) and its degree, kept as merge_junctions merges nodes, so that
// a node's chains are not looked for among all the graph's.
struct Incidence {
  std::vector<std::vector<std::size_t>> chains;
  std::vector<int> degree;  // PixelGraph::degree

  explicit Incidence(const PixelGraph& g) : chains(g.nodes.size()), degree(g.nodes.size(), 0) {
    for (std::size_t i = 0; i < g.chains.size(); ++i) {
      const PixelChain& c = g.chains[i];
      chains[static_cast<std::size_t>(c.from)].push_back(i);
      if (c.to != c.from) chains[static_cast<std::size_t>(c.to)].push_back(i);
      if (c.alive) ++degree[static_cast<std::size_t>(c.from)], ++degree[static_cast<std::size_t>(c.to)];
    }
  }

  // The chain between `keep` and `gone` has died: `gone`'s chains now end at `keep`.
  void merge(PixelGraph& g, int keep, int gone) {
    auto& kept = chains[static_cast<std::size_t>(keep)];
    for (std::size_t i : chains[static_cast<std::size_t>(gone)]) {
      PixelChain& c = g.chains[i];
      if (c.from == gone) c.from = keep;
      if (c.to == gone) c.to = keep;
      if (std::find(kept.begin(), kept.end(), i) == kept.end()) kept.push_back(i);
    }
    chains[static_cast<std::size_t>(gone)].clear();
    degree[static_cast<std::size_t>(keep)] += degree[static_cast<std::size_t>(gone)] - 2;
    degree[static_cast<std::size_t>(gone)] = 0;
  }
};

// The directions in which the chains at `node`, other than `skip`, leave it. A chain shorter than
// `split_px` to another branch node (the other half of a crossing the skeleton split, not merged
// yet) stands for that node's own chains.
std::vector<cv::Point2d> other_directions(const PixelGraph& g, const Incidence& at, int node, const PixelChain& skip,
                                          double reach, double split_px = 0) {
  std::vector<cv::Point2d> dirs;
  for (std::size_t i : at.chains[static_cast<std::size_t>(node)]) {
    const PixelChain& c = g.chains[i];
    if (!c.alive || &c == &skip) continue;
    const int other = c.from == node ? c.to : c.from;
    if (split_px <= 0 || other == node || at.degree[static_cast<std::size_t>(other)] < 3 || g.length(c) >= split_px) {
      dirs.push_back(leaving(c, node, reach));
      continue;
    }
    const auto past = other_directions(g, at, other, c, reach);
    dirs.insert(dirs.end(), past.begin(), past.end());
  }
  return dirs;
}

// Half the smallest angle between the given directions, as its sine: 1 for the bar of a T, small
// where two lines cross at a narrow angle.
double half_angle_sine(const std::vector<cv::Point2d>& dirs) {
  double smallest = CV_PI;
  for (std::size_t i = 0; i < dirs.size(); ++i)
    for (std::size_t j = i + 1; j < dirs.size(); ++j) smallest = std::min(smallest, angle_between(dirs[i], dirs[j]));
  return std::max(0.1, std::sin(0.5 * smallest));
}

// Whether a line runs straight through from one node to the other: a chain leaving the first
// in about the opposite direction of one leaving the second (what two crossing lines leave).
bool passes_through(const std::vector<cv::Point2d>& at_a, const std::vector<cv::Point2d>& at_b) {
  for (const auto& a : at_a)
    for (const auto& b : at_b)
      if (angle_between(a, -b) < kContinuation) return true;
  return false;
}

// Whether two of the directions continue each other, a line passing straight through the node,
// and `rung` crosses that line.
bool line_across(const std::vector<cv::Point2d>& dirs, cv::Point2d rung) {
  for (std::size_t i = 0; i < dirs.size(); ++i)
    for (std::size_t j = i + 1; j < dirs.size(); ++j)
      if (angle_between(dirs[i], -dirs[j]) < kContinuation &&
          std::min(angle_between(rung, dirs[i]), angle_between(rung, dirs[j])) >= kRungAcross)
        return true;
  return false;
}

// The stem of a T at `node` whose bar carries on along `chain`: of the node's two other chains,
// one continues the chain within kContinuation and the other leaves that line at kStemAcross or
// more. None at a node of another shape.
std::optional<cv::Point2d> stem_off_bar(const std::vector<cv::Point2d>& dirs, cv::Point2d chain) {
  if (dirs.size() != 2) return std::nullopt;
  for (int bar = 0; bar < 2; ++bar) {
    const cv::Point2d stem = dirs[static_cast<std::size_t>(1 - bar)];
    if (angle_between(dirs[static_cast<std::size_t>(bar)], -chain) < kContinuation &&
        std::min(angle_between(stem, chain), angle_between(stem, -chain)) >= kStemAcross)
      return stem;
  }
  return std::nullopt;
}

}  // namespace

void merge_junctions(PixelGraph& g, const LineWidth& width, const CleanupOptions& o) {
  // The branch points each node stands for, so that merges cannot walk a node away from them.
  std::vector<std::vector<cv::Point2d>> members(g.nodes.size());
  for (std::size_t n = 0; n < g.nodes.size(); ++n) members[n] = {g.nodes[n].position};
  Incidence at(g);
  for (bool changed = true; changed;) {
    changed = false;
    for (auto& c : g.chains) {
      if (!c.alive || c.from == c.to || at.degree[static_cast<std::size_t>(c.from)] < 3 || at.degree[static_cast<std::size_t>(c.to)] < 3)
        continue;
      // Two lines of width w crossing at angle phi leave the skeleton's two branch points about
      // w / sin(phi / 2) apart. Nodes closer than 1.5 w are one junction (a T's offset node);
      // further apart, up to 1.5 w / sin(phi / 2), only if the lines pass straight through, as
      // at an X: elsewhere (a scribble, a fan of strokes) a narrow angle is the drawing's own.
      const double w = chain_width(c, width), reach = std::max(5.0, 3 * w), length = g.length(c);
      const double split = o.junction_merge_widths * w;
      double limit = split;
      if (length >= limit) {
        const auto at_a = other_directions(g, at, c.from, c, reach), at_b = other_directions(g, at, c.to, c, reach);
        limit /= std::max(half_angle_sine(at_a), half_angle_sine(at_b));
        if (length >= limit || !passes_through(at_a, at_b)) continue;
      }
      // The merged junction must stay near every branch point it stands for: a run of merges
      // through a dense scribble would otherwise walk it far from its strokes' ends.
      const int keep = c.from, gone = c.to;
      auto joined = members[static_cast<std::size_t>(keep)];
      joined.insert(joined.end(), members[static_cast<std::size_t>(gone)].begin(), members[static_cast<std::size_t>(gone)].end());
      cv::Point2d centre(0, 0);
      for (const auto& p : joined) centre += p;
      centre *= 1.0 / static_cast<double>(joined.size());
      bool compact = true;
      for (const auto& p : joined) compact &= cv::norm(p - centre) <= 0.5 * limit + w;
      if (!compact) continue;
      // A line passing straight through each node, crossed by the chain: a rung between two
      // lines (a ladder, the stitches between a double outline), two T's however short the
      // rung. A line may cross at the rung's end, its crossing split in two nodes not merged yet.
      const auto line_across_at = [&](int node) {
        return line_across(other_directions(g, at, node, c, reach, split), leaving(c, node, reach));
      };
      // One line through both nodes, the chain a stretch of it, and a stem off each on the same
      // side: two T's on one bar, not a crossing.
      const auto tees_on_one_bar = [&] {
        const cv::Point2d along = leaving(c, c.from, reach);
        const auto stem_a = stem_off_bar(other_directions(g, at, c.from, c, reach, split), along);
        const auto stem_b = stem_off_bar(other_directions(g, at, c.to, c, reach, split), leaving(c, c.to, reach));
        return stem_a && stem_b && along.cross(*stem_a) * along.cross(*stem_b) > 0;
      };
      if (o.keep_rungs && ((line_across_at(c.from) && line_across_at(c.to)) || tees_on_one_bar())) continue;
      c.alive = false;
      at.merge(g, keep, gone);
      g.nodes[static_cast<std::size_t>(keep)].position = centre;
      members[static_cast<std::size_t>(keep)] = std::move(joined);
      g.nodes[static_cast<std::size_t>(gone)].alive = false;
      changed = true;
    }
  }
}

void prune_spurs(PixelGraph& g, const LineWidth& width, const CleanupOptions& o) {
  for (int pass = 0; pass < 2; ++pass) {
    for (auto& c : g.chains) {
      if (!c.alive || c.from == c.to) continue;
      const int da = g.degree(c.from), db = g.degree(c.to);
      const double length = g.length(c);
      if (da == 1 && db == 1) {  // an isolated speck of skeleton
        if (length < o.spur_min_px) c.alive = false, g.nodes[static_cast<std::size_t>(c.from)].alive = false,
                                    g.nodes[static_cast<std::size_t>(c.to)].alive = false;
        continue;
      }
      // A spur hangs from a branch node (3 or more chains) and ends free.
      if (!((da == 1 && db >= 3) || (db == 1 && da >= 3))) continue;
      const int end = da == 1 ? c.from : c.to;
      // Thinning leaves spurs inside the blob of ink around a junction: a spur whose free end
      // lies within the junction's inscribed disc (radius: the distance to paper there) goes.
      const int branch = da == 1 ? c.to : c.from;
      const double inside = o.spur_radii * 0.5 * (width.at(g.nodes[static_cast<std::size_t>(branch)].position) + 1);
      const double limit = std::max({o.spur_min_px, inside, o.overshoot_px});
      if (length < limit) c.alive = false, g.nodes[static_cast<std::size_t>(end)].alive = false;
    }
  }
}

void resolve_cusps(PixelGraph& g, const LineWidth& width, const CleanupOptions& o) {
  for (std::size_t k = 0; k < g.chains.size(); ++k) {
    PixelChain& tail = g.chains[k];
    if (!tail.alive || tail.from == tail.to) continue;
    const bool from_free = g.degree(tail.from) == 1;
    const int tip = from_free ? tail.from : tail.to, fork = from_free ? tail.to : tail.from;
    if (g.degree(tip) != 1 || g.degree(fork) != 3) continue;
    std::vector<std::size_t> arms;
    for (std::size_t m = 0; m < g.chains.size(); ++m)
      if (m != k && g.chains[m].alive && (g.chains[m].from == fork || g.chains[m].to == fork)) arms.push_back(m);
    if (arms.size() != 2 || g.chains[arms[0]].from == g.chains[arms[0]].to || g.chains[arms[1]].from == g.chains[arms[1]].to) continue;
    const double w = chain_width(tail, width), reach = std::max(5.0, 3 * w);
    const cv::Point2d a = leaving(g.chains[arms[0]], fork, reach), b = leaving(g.chains[arms[1]], fork, reach);
    const double spread = angle_between(a, b);
    if (spread >= o.cusp_degrees * CV_PI / 180) continue;
    // The tail runs on from the fork away from both arms, about as long as the arms of lines of
    // width w stay merged: w / sin(spread / 2) from the tip, with a width's slack, or up to 12
    // widths, since arms that curve into the tip (a feather's) stay merged longer than straight.
    const cv::Point2d bisector = a * (1 / std::max(1e-9, cv::norm(a))) + b * (1 / std::max(1e-9, cv::norm(b)));
    if (angle_between(leaving(tail, fork, reach), -bisector) > kContinuation) continue;
    if (g.length(tail) > std::max(12 * w, 1.5 * w / std::max(0.1, std::sin(0.5 * spread)) + w)) continue;
    // The arms carried on to the tip: the tail's pixels from the tip to the fork, then each arm.
    std::vector<cv::Point> to_fork = from_node(tail, tip);
    for (std::size_t m : arms) {
      PixelChain& arm = g.chains[m];
      std::vector<cv::Point> p = to_fork;
      const auto rest = from_node(arm, fork);
      p.insert(p.end(), rest.begin() + 1, rest.end());
      const int far = arm.from == fork ? arm.to : arm.from;
      arm = {tip, far, std::move(p)};
    }
    tail.alive = false;
    g.nodes[static_cast<std::size_t>(fork)].alive = false;
  }
}

void close_gaps(PixelGraph& g, const CleanupOptions& o) {
  // Free ends, with the direction pointing out of their chain.
  struct End {
    int node;
    cv::Point2d outward;
  };
  std::vector<End> ends;
  for (const auto& c : g.chains) {
    if (!c.alive || c.from == c.to) continue;
    for (int node : {c.from, c.to}) {
      if (g.degree(node) != 1) continue;
      const auto p = from_node(c, node);
      const cv::Point2d back = p[std::min<std::size_t>(p.size() - 1, 4)];
      ends.push_back({node, g.nodes[static_cast<std::size_t>(node)].position - back});
    }
  }
  std::vector<bool> used(ends.size(), false);
  for (std::size_t i = 0; i < ends.size(); ++i) {
    if (used[i]) continue;
    const cv::Point2d pi = g.nodes[static_cast<std::size_t>(ends[i].node)].position;
    std::size_t best = ends.size();
    double best_d = o.gap_px;
    for (std::size_t j = 0; j < ends.size(); ++j) {
      if (j == i || used[j]) continue;
      const cv::Point2d d = g.nodes[static_cast<std::size_t>(ends[j].node)].position - pi;
      const double dist = cv::norm(d);
      if (dist > best_d || dist == 0) continue;
      if (d.dot(ends[i].outward) <= 0 || (-d).dot(ends[j].outward) <= 0) continue;  // not facing
      best = j, best_d = dist;
    }
    if (best == ends.size()) continue;
    used[i] = used[best] = true;
    PixelChain bridge{ends[i].node, ends[best].node, {}};
    cv::LineIterator line(cv::Point(pi), cv::Point(g.nodes[static_cast<std::size_t>(ends[best].node)].position), 8);
    for (int k = 0; k < line.count; ++k, ++line) bridge.pixels.push_back(line.pos());
    g.chains.push_back(std::move(bridge));
  }
}

void dissolve_passing_nodes(PixelGraph& g) {
  for (std::size_t n = 0; n < g.nodes.size(); ++n) {
    const int node = static_cast<int>(n);
    if (!g.nodes[n].alive || g.degree(node) != 2) continue;
    int first = -1, second = -1;
    for (std::size_t k = 0; k < g.chains.size(); ++k) {
      const auto& c = g.chains[k];
      if (!c.alive || (c.from != node && c.to != node)) continue;
      (first < 0 ? first : second) = static_cast<int>(k);
    }
    if (first < 0 || second < 0) continue;  // a loop through its own node stays as it is
    PixelChain& a = g.chains[static_cast<std::size_t>(first)];
    PixelChain& b = g.chains[static_cast<std::size_t>(second)];
    auto pa = from_node(a, node);
    std::reverse(pa.begin(), pa.end());  // ... ending at the node
    const auto pb = from_node(b, node);
    pa.insert(pa.end(), pb.begin() + 1, pb.end());
    const int start = a.from == node ? a.to : a.from, end = b.from == node ? b.to : b.from;
    a = {start, end, std::move(pa)};
    b.alive = false;
    g.nodes[n].alive = false;
  }
}

}  // namespace celkit::vectorize
