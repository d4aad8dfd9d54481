#pragma once
// The skeleton of line art as a graph of pixel chains, before any fitting: nodes where the
// skeleton ends or branches, chains of 8-connected skeleton pixels between them. The cleanup
// steps (junction merging, spur pruning, gap closing) work on this, then the chains are fitted
// into a StrokeGraph.
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace celkit::vectorize {

struct PixelNode {
  cv::Point2d position;
  bool alive = true;
};

struct PixelChain {
  int from = 0, to = 0;             // node indices; pixels.front() is at `from`
  std::vector<cv::Point> pixels;    // skeleton pixels, end to end (node pixels included)
  bool alive = true;
};

struct PixelGraph {
  std::vector<PixelNode> nodes;
  std::vector<PixelChain> chains;

  int degree(int node) const;  // live chain ends at the node (a loop counts twice)
  double length(const PixelChain& chain) const;
};

// The direction in which a chain leaves its `from` end (or its `to` end): from there to its pixel
// `reach` px along it (or its last).
cv::Point2d chain_leaving(const PixelChain& chain, bool at_from, double reach);

// Traces a one-pixel-wide skeleton (CV_8U, nonzero = skeleton): a node at every end pixel (one
// neighbour) and at every connected cluster of branch pixels (three or more neighbours, by the
// crossing number), a chain along every path between nodes, and a node on every closed loop
// that has none.
PixelGraph trace_skeleton(const cv::Mat& skeleton);

}  // namespace celkit::vectorize
