#pragma once
// Animation paths between two matched stroke chains (Kort Sec. 3.2, 5.4.1-5.4.2).
// A configuration is X = {(alpha_i, c_i, beta_i)}: position alpha_i on chain S_A corresponds to
// beta_i on S_B, and the animation path between them is the quadratic spline
//   A_i(u) = (1 - u)^2 S_A(alpha_i) + 2 (1 - u) u c_i + u^2 S_B(beta_i).
// The alphas and betas increase from 0 to 1 in the chains' *oriented* parameters: S_B is run
// backwards when `reversed` (the paper's decreasing B), and a closed chain starts at its offset.
// The mapping m is piecewise linear between the paths, and a point of the inbetween at time t
// is the Coons transformation between the two neighbouring paths A_i, A_{i+1} (Sec. 3.2):
//   I(s, t) = (1 - t) S_A(s) + t S_B(m(s)) + (1 - u) A_i(t) + u A_{i+1}(t)
//             - (1 - u)(1 - t) A_i(0) - (1 - u) t A_i(1) - u (1 - t) A_{i+1}(0) - u t A_{i+1}(1),
// u the fraction of the way from alpha_i to alpha_{i+1} (the paper writes s for u). Straight
// paths (c_i halfway) make it the linear interpolation; bent ones bend the whole stretch.
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/kort/chain_graph.h>
#include <celkit/kort/stroke_chains.h>

namespace celkit::kort {

struct AnimationPath {
  double alpha = 0, beta = 0;
  cv::Point2d control;
  bool fixed = false;  // drawn by the user: the optimisation leaves it
};

// Two open chains need not cover each other whole (celkit's extension, for the chains a
// vectorizer groups a little differently in two keys: one runs on through a junction where the
// other stops): the first path starts at alpha = 0 or at beta = 0, the last ends at alpha = 1 or
// at beta = 1, and what lies beyond them on either chain is *uncovered*, treated as an
// unassigned chain is (kort_tween.h) and charged as one in the cost, by its share of the pair's
// length. Closed chains are covered whole.
struct Configuration {
  bool reversed = false;
  double offset_a = 0, offset_b = 0;  // closed chains: the chain parameter where 0 lies
  std::vector<AnimationPath> paths;   // at least 2; alphas and betas increasing
};

// The cost's weights (Sec. 5.4.2): translation the most important, the others equal.
struct CostWeights {
  double translation = 2, curvature = 1, spacing = 1;
  // celkit's: a path bends only as far as the other terms ask, measured against its own chord
  // (an arc as deep as the motion is long costs this much; a key that barely moves, barely bends)
  double bending = 0.5;
  double uncovered = 2;   // per unit share of the pair's length left uncovered (two unassigned chains)
};

// Two chains with what the cost measures against: the frames translation is taken relative to
// (ChainGraph::frame; a point of A at rest in its frame is carried to B by the frames' motion)
// and the length `scale` a translation is measured in.
class ChainPair {
 public:
  ChainPair(const Chain& a, const Chain& b, const Frame& frame_a, const Frame& frame_b, double scale);
  // With the frames' motion known (frame_motion(frame_a, frame_b)).
  ChainPair(const Chain& a, const Chain& b, const Frame& frame_a, const Frame& frame_b, const cv::Matx22d& motion,
            double scale);

  const Chain& a() const { return *a_; }
  const Chain& b() const { return *b_; }
  double scale() const { return scale_; }
  // A point of key A carried to key B by the frames' motion, and back.
  cv::Point2d carry(cv::Point2d p) const;
  cv::Point2d carry_back(cv::Point2d q) const;
  // Oriented parameters to the chains' own.
  double chain_a(const Configuration& x, double alpha) const;
  double chain_b(const Configuration& x, double beta) const;
  // The inverse of chain_a: the oriented parameter of chain A's point s.
  double oriented_a(const Configuration& x, double s) const;
  double oriented_b(const Configuration& x, double s) const;

  cv::Point2d point_a(const Configuration& x, double alpha) const { return a_->at(chain_a(x, alpha)); }
  cv::Point2d point_b(const Configuration& x, double beta) const { return b_->at(chain_b(x, beta)); }
  double map(const Configuration& x, double s) const;                          // m(s)
  cv::Point2d path(const Configuration& x, std::size_t i, double u) const;     // A_i(u)
  cv::Point2d inbetween(const Configuration& x, double s, double t) const;     // I(s, t)
  // I(s, t) at many s (increasing) at once, each path's ends looked up once.
  void inbetweens(const Configuration& x, const std::vector<double>& s, double t, Polyline& out) const;
  // The share of the two chains' length that the configuration leaves uncovered.
  double uncovered(const Configuration& x) const;
  // Sec. 5.4.2, sampled at kCostSamples points on the keys and on the inbetween at t = 1/2:
  // translation relative to the references, local curvature (turning angles) and the distance
  // between neighbouring points, compared between the keys; the inbetween's curvature and
  // spacing outside the keys' range (non-monotone across time) charged too; plus the bending of
  // the paths and the uncovered share.
  double cost(const Configuration& x, const CostWeights& w = {}) const;

 private:
  std::size_t span(const Configuration& x, double s, double* u) const;

  const Chain* a_;
  const Chain* b_;
  Frame frame_a_, frame_b_;
  cv::Matx22d motion_, inverse_;  // frame_motion(frame_a, frame_b) and its inverse
  double scale_;
};

inline constexpr int kCostSamples = 24;

}  // namespace celkit::kort
