#include <celkit/kort/configuration.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <opencv2/core.hpp>

namespace celkit::kort {
namespace {

constexpr double kSpacingFloor = 0.5;  // px added to every spacing before its logarithm

double wrap(double s) { return s - std::floor(s); }

double turning(cv::Point2d p, cv::Point2d q, cv::Point2d r) {
  const cv::Point2d d1 = q - p, d2 = r - q;
  if (d1.dot(d1) < 1e-12 || d2.dot(d2) < 1e-12) return 0;
  return std::atan2(d1.cross(d2), d1.dot(d2));
}

// How far v lies outside the range of a and b: what a quantity that should change monotonically
// across time is charged for going past both keys.
double outside(double v, double a, double b) {
  return std::max(0.0, v - std::max(a, b)) + std::max(0.0, std::min(a, b) - v);
}

}  // namespace

ChainPair::ChainPair(const Chain& a, const Chain& b, const Frame& frame_a, const Frame& frame_b, double scale)
    : ChainPair(a, b, frame_a, frame_b, frame_motion(frame_a, frame_b), scale) {}

ChainPair::ChainPair(const Chain& a, const Chain& b, const Frame& frame_a, const Frame& frame_b, const cv::Matx22d& motion,
                     double scale)
    : a_(&a), b_(&b), frame_a_(frame_a), frame_b_(frame_b), motion_(motion), inverse_(motion.inv()), scale_(scale) {}

cv::Point2d ChainPair::carry(cv::Point2d p) const {
  const cv::Vec2d d = motion_ * cv::Vec2d(p.x - frame_a_.centre.x, p.y - frame_a_.centre.y);
  return frame_b_.centre + cv::Point2d(d[0], d[1]);
}

cv::Point2d ChainPair::carry_back(cv::Point2d q) const {
  const cv::Vec2d d = inverse_ * cv::Vec2d(q.x - frame_b_.centre.x, q.y - frame_b_.centre.y);
  return frame_a_.centre + cv::Point2d(d[0], d[1]);
}

double ChainPair::chain_a(const Configuration& x, double alpha) const {
  return a_->closed ? wrap(x.offset_a + alpha) : alpha;
}

double ChainPair::chain_b(const Configuration& x, double beta) const {
  const double oriented = x.reversed ? 1 - beta : beta;
  return b_->closed ? wrap(x.offset_b + oriented) : oriented;
}

double ChainPair::oriented_a(const Configuration& x, double s) const { return a_->closed ? wrap(s - x.offset_a) : s; }

double ChainPair::oriented_b(const Configuration& x, double s) const {
  const double o = b_->closed ? wrap(s - x.offset_b) : s;
  return x.reversed ? 1 - o : o;
}

std::size_t ChainPair::span(const Configuration& x, double s, double* u) const {
  const auto& p = x.paths;
  std::size_t i = 0;
  while (i + 2 < p.size() && s > p[i + 1].alpha) ++i;
  const double width = p[i + 1].alpha - p[i].alpha;
  *u = width > 0 ? std::clamp((s - p[i].alpha) / width, 0.0, 1.0) : 0.0;
  return i;
}

double ChainPair::map(const Configuration& x, double s) const {
  double u = 0;
  const std::size_t i = span(x, s, &u);
  return x.paths[i].beta + u * (x.paths[i + 1].beta - x.paths[i].beta);
}

cv::Point2d ChainPair::path(const Configuration& x, std::size_t i, double u) const {
  const AnimationPath& p = x.paths[i];
  return (1 - u) * (1 - u) * point_a(x, p.alpha) + 2 * (1 - u) * u * p.control + u * u * point_b(x, p.beta);
}

cv::Point2d ChainPair::inbetween(const Configuration& x, double s, double t) const {
  double u = 0;
  const std::size_t i = span(x, s, &u);
  const double beta = x.paths[i].beta + u * (x.paths[i + 1].beta - x.paths[i].beta);
  const cv::Point2d a0 = point_a(x, x.paths[i].alpha), a1 = point_b(x, x.paths[i].beta);
  const cv::Point2d b0 = point_a(x, x.paths[i + 1].alpha), b1 = point_b(x, x.paths[i + 1].beta);
  return (1 - t) * point_a(x, s) + t * point_b(x, beta) + (1 - u) * path(x, i, t) + u * path(x, i + 1, t) -
         (1 - u) * ((1 - t) * a0 + t * a1) - u * ((1 - t) * b0 + t * b1);
}

void ChainPair::inbetweens(const Configuration& x, const std::vector<double>& samples, double t, Polyline& out) const {
  const std::size_t n = x.paths.size();
  thread_local std::vector<cv::Point2d> from, to, along;
  from.resize(n), to.resize(n), along.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    from[i] = point_a(x, x.paths[i].alpha), to[i] = point_b(x, x.paths[i].beta);
    along[i] = (1 - t) * (1 - t) * from[i] + 2 * (1 - t) * t * x.paths[i].control + t * t * to[i];  // A_i(t)
  }
  out.resize(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    double u = 0;
    const std::size_t i = span(x, samples[k], &u);
    const double beta = x.paths[i].beta + u * (x.paths[i + 1].beta - x.paths[i].beta);
    out[k] = (1 - t) * point_a(x, samples[k]) + t * point_b(x, beta) + (1 - u) * along[i] + u * along[i + 1] -
             (1 - u) * ((1 - t) * from[i] + t * to[i]) - u * ((1 - t) * from[i + 1] + t * to[i + 1]);
  }
}

double ChainPair::uncovered(const Configuration& x) const {
  const double la = a_->length(), lb = b_->length();
  const double a = 1 - (x.paths.back().alpha - x.paths.front().alpha), b = 1 - (x.paths.back().beta - x.paths.front().beta);
  return la + lb > 0 ? (a * la + b * lb) / (la + lb) : 0;
}

double ChainPair::cost(const Configuration& x, const CostWeights& w) const {
  std::array<cv::Point2d, kCostSamples> pa, pb, pt;
  // Each path's ends and its point at t = 1/2, once: the samples' inbetweens are made of them.
  const std::size_t n = x.paths.size();
  thread_local std::vector<cv::Point2d> from, to, middle;  // reused: the cost runs millions of times
  from.resize(n), to.resize(n), middle.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    from[i] = point_a(x, x.paths[i].alpha), to[i] = point_b(x, x.paths[i].beta);
    middle[i] = 0.25 * from[i] + 0.5 * x.paths[i].control + 0.25 * to[i];
  }
  double translation = 0;
  const double first = x.paths.front().alpha, last = x.paths.back().alpha;
  for (int k = 0; k < kCostSamples; ++k) {
    const double s = first + (last - first) * k / (kCostSamples - 1);
    double u = 0;
    const std::size_t i = span(x, s, &u);
    pa[k] = point_a(x, s), pb[k] = point_b(x, x.paths[i].beta + u * (x.paths[i + 1].beta - x.paths[i].beta));
    // I(s, 1/2) of the header, from the precomputed path points.
    pt[k] = 0.5 * (pa[k] + pb[k]) + (1 - u) * middle[i] + u * middle[i + 1] - (1 - u) * 0.5 * (from[i] + to[i]) -
            u * 0.5 * (from[i + 1] + to[i + 1]);
    const cv::Point2d d = pb[k] - carry(pa[k]);
    translation += d.dot(d);
  }
  translation /= kCostSamples * scale_ * scale_;
  double curvature = 0, spacing = 0;
  for (int k = 0; k + 1 < kCostSamples; ++k) {
    const double da = std::log(cv::norm(pa[k + 1] - pa[k]) + kSpacingFloor);
    const double db = std::log(cv::norm(pb[k + 1] - pb[k]) + kSpacingFloor);
    const double dt = std::log(cv::norm(pt[k + 1] - pt[k]) + kSpacingFloor);
    spacing += (db - da) * (db - da) + outside(dt, da, db) * outside(dt, da, db);
    if (k == 0) continue;
    const double ka = turning(pa[k - 1], pa[k], pa[k + 1]), kb = turning(pb[k - 1], pb[k], pb[k + 1]);
    const double kt = turning(pt[k - 1], pt[k], pt[k + 1]);
    curvature += (kb - ka) * (kb - ka) + outside(kt, ka, kb) * outside(kt, ka, kb);
  }
  curvature /= (kCostSamples - 2) * (std::numbers::pi / 4) * (std::numbers::pi / 4);
  spacing /= kCostSamples - 1;
  double bending = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d chord = to[i] - from[i], d = x.paths[i].control - 0.5 * (from[i] + to[i]);
    bending += d.dot(d) / (chord.dot(chord) + 1);
  }
  bending /= x.paths.size();
  const double covered = 1 - uncovered(x);
  return covered * (w.translation * translation + w.curvature * curvature + w.spacing * spacing + w.bending * bending) +
         w.uncovered * uncovered(x);
}

}  // namespace celkit::kort
