#include <celkit/tween/joint_motion.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>

#include <celkit/tween/stroke_deformation.h>

namespace celkit::tween {
namespace {

constexpr int kPathSamples = 64;
constexpr int kBezierRounds = 8;  // parameter refinements of the Bezier fit

cv::Point2d bezier(const std::array<cv::Point2d, 4>& c, double u) {
  const double v = 1 - u;
  return v * v * v * c[0] + 3 * v * v * u * c[1] + 3 * v * u * u * c[2] + u * u * u * c[3];
}

cv::Point2d derivative(const std::array<cv::Point2d, 4>& c, double u) {
  const double v = 1 - u;
  return 3 * v * v * (c[1] - c[0]) + 6 * v * u * (c[2] - c[1]) + 3 * u * u * (c[3] - c[2]);
}

cv::Point2d second_derivative(const std::array<cv::Point2d, 4>& c, double u) {
  return 6 * (1 - u) * (c[2] - 2 * c[1] + c[0]) + 6 * u * (c[3] - 2 * c[2] + c[1]);
}

// The normal equations of the two inner control points at the samples' parameters, the ends
// held. False if they are singular.
bool fit_inner_points(const Polyline& sketch, const std::vector<double>& u, std::array<cv::Point2d, 4>& c) {
  cv::Matx22d m = cv::Matx22d::zeros();
  cv::Point2d r1(0, 0), r2(0, 0);
  for (std::size_t i = 0; i < sketch.size(); ++i) {
    const double v = 1 - u[i];
    const double b0 = v * v * v, b1 = 3 * v * v * u[i], b2 = 3 * v * u[i] * u[i], b3 = u[i] * u[i] * u[i];
    const cv::Point2d r = sketch[i] - b0 * c[0] - b3 * c[3];
    m(0, 0) += b1 * b1, m(0, 1) += b1 * b2, m(1, 1) += b2 * b2;
    r1 += b1 * r, r2 += b2 * r;
  }
  const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(0, 1);
  if (std::abs(det) < 1e-12) return false;
  c[1] = (m(1, 1) * r1 - m(0, 1) * r2) / det;
  c[2] = (m(0, 0) * r2 - m(0, 1) * r1) / det;
  return true;
}

}  // namespace

std::array<cv::Point2d, 4> fit_cubic_bezier(const Polyline& sketch) {
  const cv::Point2d p0 = sketch.front(), p3 = sketch.back();
  std::array<cv::Point2d, 4> c{p0, p0 + (p3 - p0) / 3, p0 + 2 * (p3 - p0) / 3, p3};
  const std::vector<double> s = arc_lengths(sketch);
  if (sketch.size() < 3 || s.back() <= 0) return c;
  std::vector<double> u;
  for (double length : s) u.push_back(length / s.back());
  for (int round = 0; round < kBezierRounds; ++round) {
    if (!fit_inner_points(sketch, u, c)) return c;
    // Newton's step on each parameter towards the curve's point nearest its sample.
    for (std::size_t i = 1; i + 1 < u.size(); ++i) {
      const cv::Point2d r = bezier(c, u[i]) - sketch[i], d1 = derivative(c, u[i]), d2 = second_derivative(c, u[i]);
      const double denominator = d1.dot(d1) + r.dot(d2);
      if (std::abs(denominator) > 1e-12) u[i] = std::clamp(u[i] - r.dot(d1) / denominator, 0.0, 1.0);
    }
  }
  fit_inner_points(sketch, u, c);
  return c;
}

Polyline sample_bezier(const std::array<cv::Point2d, 4>& curve, int samples) {
  Polyline out;
  for (int i = 0; i < samples; ++i) out.push_back(bezier(curve, static_cast<double>(i) / (samples - 1)));
  return out;
}

JointMotion::JointMotion(const Skeleton& a, const Skeleton& b) : paths_(a.joints.size()) {
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    start_.push_back(a.joints[j].position);
    end_.push_back(b.joints[b.joint_index(a.joints[j].id)].position);
    paths_[j].start = start_[j], paths_[j].end = end_[j];
  }
  for (const auto& [joint, sketch] : a.paths) {
    paths_[joint].path = retrofit_trajectory(sample_bezier(fit_cubic_bezier(sketch), kPathSamples), start_[joint], end_[joint]);
  }
  std::vector<std::vector<int>> neighbours(a.joints.size());
  for (const auto& bone : a.bones) neighbours[bone.from].push_back(bone.to), neighbours[bone.to].push_back(bone.from);
  std::vector<bool> seen(a.joints.size(), false);
  while (order_.size() < a.joints.size()) {
    // The root of the next part: of the joints not reached yet, the one that moves least.
    int root = -1;
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < a.joints.size(); ++j) {
      if (!seen[j] && cv::norm(end_[j] - start_[j]) < least) least = cv::norm(end_[j] - start_[j]), root = static_cast<int>(j);
    }
    // Breadth first over the part, each joint hanging from the one it was reached from.
    seen[root] = true;
    const std::size_t first = order_.size();
    order_.push_back({root, -1});
    for (std::size_t k = first; k < order_.size(); ++k) {
      for (int n : neighbours[order_[k].joint]) {
        if (!seen[n]) seen[n] = true, order_.push_back({n, order_[k].joint});
      }
    }
  }
}

std::vector<cv::Point2d> JointMotion::at(double t) const {
  std::vector<cv::Point2d> out(start_.size());
  for (const Step& step : order_) {
    const int j = step.joint, p = step.parent;
    if (paths_[j].path.size() >= 2 || p < 0) {
      out[j] = paths_[j].at(t);  // the sketched path, or a root's straight line
      continue;
    }
    const cv::Point2d d0 = start_[j] - start_[p], d1 = end_[j] - end_[p];
    const double angle = direction({0, 0}, d0) + t * angle_difference(direction({0, 0}, d1), direction({0, 0}, d0));
    const double length = (1 - t) * cv::norm(d0) + t * cv::norm(d1);
    out[j] = out[p] + length * cv::Point2d(std::cos(angle), std::sin(angle));
  }
  return out;
}

}  // namespace celkit::tween
