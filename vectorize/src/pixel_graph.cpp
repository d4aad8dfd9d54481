#include <celkit/vectorize/pixel_graph.h>

#include <cmath>
#include <set>

#include <opencv2/imgproc.hpp>

namespace celkit::vectorize {
namespace {

// The 8 neighbours in circular order, for the crossing number.
const cv::Point kRing[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

bool on(const cv::Mat& m, cv::Point p) { return p.x >= 0 && p.y >= 0 && p.x < m.cols && p.y < m.rows && m.at<uchar>(p); }

int neighbours(const cv::Mat& m, cv::Point p) {
  int n = 0;
  for (const auto& d : kRing) n += on(m, p + d);
  return n;
}

// Transitions from off to on around the ring: 1 inside a line, 1 at an end, 3+ at a branch.
int crossings(const cv::Mat& m, cv::Point p) {
  int n = 0;
  for (int k = 0; k < 8; ++k) n += !on(m, p + kRing[k]) && on(m, p + kRing[(k + 1) % 8]);
  return n;
}

}  // namespace

int PixelGraph::degree(int node) const {
  int d = 0;
  for (const auto& c : chains) d += c.alive ? (c.from == node) + (c.to == node) : 0;
  return d;
}

double PixelGraph::length(const PixelChain& chain) const {
  double l = 0;
  for (std::size_t i = 1; i < chain.pixels.size(); ++i) l += cv::norm(chain.pixels[i] - chain.pixels[i - 1]);
  return l;
}

cv::Point2d chain_leaving(const PixelChain& c, bool at_from, double reach) {
  const auto at = [&](std::size_t k) { return c.pixels[at_from ? k : c.pixels.size() - 1 - k]; };
  std::size_t k = 1;
  double along = 0;
  for (; k < c.pixels.size() && along < reach; ++k) along += cv::norm(at(k) - at(k - 1));
  return cv::Point2d(at(k - 1) - at(0));
}

namespace {

// The skeleton being traced: its pixels, the node each node pixel belongs to (-1 for chain
// pixels), and the chain pixels already walked.
struct Tracing {
  cv::Mat sk;       // CV_8U 0/255
  cv::Mat node_of;  // CV_32S
  cv::Mat visited;  // CV_8U
  PixelGraph graph;

  int add_node(cv::Point2d p) {
    graph.nodes.push_back({p});
    return static_cast<int>(graph.nodes.size()) - 1;
  }
};

// Node pixels: an end (at most one neighbour) is a node of its own; branch pixels (three or more
// neighbours, three or more crossings) are grouped into 8-connected clusters, one node each, at
// the cluster's mean.
void find_nodes(Tracing& tr) {
  const cv::Mat& sk = tr.sk;
  cv::Mat branch(sk.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < sk.rows; ++y) {
    for (int x = 0; x < sk.cols; ++x) {
      if (!sk.at<uchar>(y, x)) continue;
      const cv::Point p(x, y);
      const int n = neighbours(sk, p);
      if (n == 1 || n == 0) tr.node_of.at<int>(p) = tr.add_node(cv::Point2d(p));
      else if (n >= 3 && crossings(sk, p) >= 3) branch.at<uchar>(p) = 255;
    }
  }
  cv::Mat labels;
  const int clusters = cv::connectedComponents(branch, labels, 8, CV_32S);
  const int first_cluster = static_cast<int>(tr.graph.nodes.size());
  std::vector<cv::Point2d> sums(static_cast<std::size_t>(clusters), {0, 0});
  std::vector<int> counts(static_cast<std::size_t>(clusters), 0);
  for (int y = 0; y < sk.rows; ++y) {
    for (int x = 0; x < sk.cols; ++x) {
      const int k = labels.at<int>(y, x);
      if (k == 0) continue;
      sums[static_cast<std::size_t>(k)] += cv::Point2d(x, y);
      ++counts[static_cast<std::size_t>(k)];
      tr.node_of.at<int>(y, x) = first_cluster + k - 1;
    }
  }
  for (int k = 1; k < clusters; ++k)
    tr.add_node(sums[static_cast<std::size_t>(k)] * (1.0 / counts[static_cast<std::size_t>(k)]));
}

// The next pixel of a walk at p (coming from `previous`, started at node `from`): 4-neighbours
// first, so a staircase is walked pixel by pixel without skipping corners. A node pixel ends the
// walk, except the start node right after leaving it; (-1, -1) if there is none.
cv::Point next_step(const Tracing& tr, cv::Point p, cv::Point previous, int from, std::size_t walked) {
  for (int pass = 0; pass < 2; ++pass) {
    for (int k = pass; k < 8; k += 2) {  // pass 0: 4-neighbours, pass 1: diagonals
      const cv::Point q = p + kRing[k];
      if (q == previous || !on(tr.sk, q)) continue;
      const int node = tr.node_of.at<int>(q);
      if (node >= 0 && !(node == from && walked <= 2)) return q;
      if (node < 0 && !tr.visited.at<uchar>(q)) return q;
    }
  }
  return {-1, -1};
}

// Walks from node pixel `start` through `next` to the next node pixel, and records the chain.
void walk_chain(Tracing& tr, cv::Point start, cv::Point next, int from) {
  PixelChain chain;
  chain.from = from;
  chain.pixels = {start};
  cv::Point previous = start, p = next;
  while (true) {
    chain.pixels.push_back(p);
    if (tr.node_of.at<int>(p) >= 0) {
      chain.to = tr.node_of.at<int>(p);
      break;
    }
    tr.visited.at<uchar>(p) = 255;
    const cv::Point step = next_step(tr, p, previous, from, chain.pixels.size());
    if (step.x < 0) {  // a dead end inside a chain cannot happen on a clean skeleton: end here
      chain.to = tr.add_node(cv::Point2d(p));
      break;
    }
    previous = p, p = step;
  }
  tr.graph.chains.push_back(std::move(chain));
}

// From every node pixel along each unvisited neighbour; nodes whose pixels touch get one short
// chain per pair.
void walk_from_nodes(Tracing& tr) {
  std::set<std::pair<int, int>> touching;
  for (int y = 0; y < tr.sk.rows; ++y) {
    for (int x = 0; x < tr.sk.cols; ++x) {
      const cv::Point p(x, y);
      const int node = tr.node_of.at<int>(p);
      if (node < 0) continue;
      for (const auto& d : kRing) {
        const cv::Point q = p + d;
        if (!on(tr.sk, q)) continue;
        const int other = tr.node_of.at<int>(q);
        if (other < 0 && !tr.visited.at<uchar>(q)) {
          walk_chain(tr, p, q, node);
        } else if (other > node && touching.insert({node, other}).second) {
          tr.graph.chains.push_back({node, other, {p, q}});
        }
      }
    }
  }
}

// Closed loops with no node: one is started at any unvisited pixel.
void walk_loops(Tracing& tr) {
  for (int y = 0; y < tr.sk.rows; ++y) {
    for (int x = 0; x < tr.sk.cols; ++x) {
      const cv::Point p(x, y);
      if (!tr.sk.at<uchar>(p) || tr.visited.at<uchar>(p) || tr.node_of.at<int>(p) >= 0) continue;
      const int node = tr.add_node(cv::Point2d(p));
      tr.node_of.at<int>(p) = node;
      for (const auto& d : kRing) {
        const cv::Point q = p + d;
        if (on(tr.sk, q) && !tr.visited.at<uchar>(q) && tr.node_of.at<int>(q) < 0) {
          walk_chain(tr, p, q, node);
          break;
        }
      }
    }
  }
}

}  // namespace

PixelGraph trace_skeleton(const cv::Mat& skeleton) {
  Tracing tr;
  tr.sk = skeleton != 0;
  tr.node_of = cv::Mat(tr.sk.size(), CV_32S, cv::Scalar(-1));
  tr.visited = cv::Mat(tr.sk.size(), CV_8U, cv::Scalar(0));
  find_nodes(tr);
  walk_from_nodes(tr);
  walk_loops(tr);
  return std::move(tr.graph);
}

}  // namespace celkit::vectorize
