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

PixelGraph trace_skeleton(const cv::Mat& skeleton) {
  const cv::Mat sk = skeleton != 0;
  PixelGraph graph;
  // Node pixels: ends, and branch pixels grouped into clusters (8-connected).
  cv::Mat node_of(sk.size(), CV_32S, cv::Scalar(-1));
  cv::Mat branch(sk.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < sk.rows; ++y) {
    for (int x = 0; x < sk.cols; ++x) {
      if (!sk.at<uchar>(y, x)) continue;
      const cv::Point p(x, y);
      const int n = neighbours(sk, p);
      if (n == 1 || n == 0) {
        node_of.at<int>(p) = static_cast<int>(graph.nodes.size());
        graph.nodes.push_back({cv::Point2d(p)});
      } else if (n >= 3 && crossings(sk, p) >= 3) {
        branch.at<uchar>(p) = 255;
      }
    }
  }
  cv::Mat labels;
  const int clusters = cv::connectedComponents(branch, labels, 8, CV_32S);
  const int first_cluster = static_cast<int>(graph.nodes.size());
  std::vector<cv::Point2d> sums(static_cast<std::size_t>(clusters), {0, 0});
  std::vector<int> counts(static_cast<std::size_t>(clusters), 0);
  for (int y = 0; y < sk.rows; ++y) {
    for (int x = 0; x < sk.cols; ++x) {
      const int k = labels.at<int>(y, x);
      if (k == 0) continue;
      sums[static_cast<std::size_t>(k)] += cv::Point2d(x, y);
      ++counts[static_cast<std::size_t>(k)];
      node_of.at<int>(y, x) = first_cluster + k - 1;
    }
  }
  for (int k = 1; k < clusters; ++k) graph.nodes.push_back({sums[static_cast<std::size_t>(k)] * (1.0 / counts[static_cast<std::size_t>(k)])});

  // Walk from every node pixel along each unvisited neighbour until another node pixel.
  cv::Mat visited(sk.size(), CV_8U, cv::Scalar(0));
  const auto walk = [&](cv::Point start, cv::Point next, int from) {
    PixelChain chain;
    chain.from = from;
    chain.pixels = {start};
    cv::Point previous = start, p = next;
    while (true) {
      chain.pixels.push_back(p);
      if (node_of.at<int>(p) >= 0) {
        chain.to = node_of.at<int>(p);
        break;
      }
      visited.at<uchar>(p) = 255;
      // Prefer 4-neighbours, so a staircase is walked pixel by pixel without skipping corners.
      cv::Point step(-1, -1);
      for (int pass = 0; pass < 2 && step.x < 0; ++pass) {
        for (int k = pass; k < 8; k += 2) {  // pass 0: 4-neighbours, pass 1: diagonals
          const cv::Point q = p + kRing[k];
          if (q == previous || !on(sk, q)) continue;
          if (node_of.at<int>(q) >= 0 && !(node_of.at<int>(q) == from && chain.pixels.size() <= 2)) {
            step = q;
            break;
          }
          if (node_of.at<int>(q) < 0 && !visited.at<uchar>(q)) {
            step = q;
            break;
          }
        }
      }
      if (step.x < 0) {  // a dead end inside a chain cannot happen on a clean skeleton: end here
        chain.to = static_cast<int>(graph.nodes.size());
        graph.nodes.push_back({cv::Point2d(p)});
        break;
      }
      previous = p, p = step;
    }
    graph.chains.push_back(std::move(chain));
  };
  std::set<std::pair<int, int>> touching;  // nodes whose pixels touch: one short chain per pair
  for (int y = 0; y < sk.rows; ++y) {
    for (int x = 0; x < sk.cols; ++x) {
      const cv::Point p(x, y);
      const int node = node_of.at<int>(p);
      if (node < 0) continue;
      for (const auto& d : kRing) {
        const cv::Point q = p + d;
        if (!on(sk, q)) continue;
        const int other = node_of.at<int>(q);
        if (other < 0 && !visited.at<uchar>(q)) {
          walk(p, q, node);
        } else if (other > node && touching.insert({node, other}).second) {
          graph.chains.push_back({node, other, {p, q}});
        }
      }
    }
  }
  // Closed loops with no node: start one at any unvisited pixel.
  for (int y = 0; y < sk.rows; ++y) {
    for (int x = 0; x < sk.cols; ++x) {
      const cv::Point p(x, y);
      if (!sk.at<uchar>(p) || visited.at<uchar>(p) || node_of.at<int>(p) >= 0) continue;
      const int node = static_cast<int>(graph.nodes.size());
      graph.nodes.push_back({cv::Point2d(p)});
      node_of.at<int>(p) = node;
      for (const auto& d : kRing) {
        const cv::Point q = p + d;
        if (on(sk, q) && !visited.at<uchar>(q) && node_of.at<int>(q) < 0) {
          walk(p, q, node);
          break;
        }
      }
    }
  }
  return graph;
}

}  // namespace celkit::vectorize
