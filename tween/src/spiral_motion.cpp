#include <celkit/tween/spiral_motion.h>

#include <cmath>
#include <complex>

#include <opencv2/core.hpp>

namespace celkit::tween {
namespace {

using C = std::complex<double>;
C z(cv::Point2d p) { return {p.x, p.y}; }
cv::Point2d point(C c) { return {c.real(), c.imag()}; }

}  // namespace

cv::Point2d SpiralMotion::at(double t) const {
  if (path.size() >= 2) {
    const std::vector<double> s = arc_lengths(path);
    const double target = t * s.back();
    std::size_t k = 0;
    while (k + 2 < path.size() && s[k + 1] < target) ++k;
    const double span = s[k + 1] - s[k];
    const double f = span > 0 ? std::clamp((target - s[k]) / span, 0.0, 1.0) : 0.0;
    return path[k] + f * (path[k + 1] - path[k]);
  }
  if (linear) return start + t * (end - start);
  const C m = std::pow(scale, t) * std::polar(1.0, t * angle);
  return point(z(centre) + m * (z(start) - z(centre)));
}

SpiralMotion spiral_motion(cv::Point2d start, cv::Point2d end, const std::vector<IncidentStroke>& incident) {
  SpiralMotion motion;
  motion.start = start, motion.end = end;
  double total = 0, angle = 0, scale = 0;
  for (const auto& s : incident) {
    const C d0 = z(s.other_start) - z(start), d1 = z(s.other_end) - z(end);
    if (std::abs(d0) < 1e-9 || std::abs(d1) < 1e-9) continue;
    const double w = s.length_start + s.length_end;
    angle += w * std::arg(d1 / d0);
    scale += w * std::abs(d1) / std::abs(d0);
    total += w;
  }
  if (total <= 0) return motion;
  motion.angle = angle / total, motion.scale = scale / total;
  const C m = std::polar(motion.scale, motion.angle);
  if (std::abs(1.0 - m) < kTranslationTolerance) return motion;
  motion.centre = point((z(end) - m * z(start)) / (1.0 - m));
  motion.linear = false;
  return motion;
}

Polyline retrofit_trajectory(const Polyline& guide, cv::Point2d start, cv::Point2d end) {
  CV_Assert(guide.size() >= 2);
  const C g0 = z(guide.front()), g1 = z(guide.back());
  const C m = std::abs(g1 - g0) > 1e-9 ? (z(end) - z(start)) / (g1 - g0) : C(1, 0);
  Polyline out;
  for (const auto& p : guide) out.push_back(point(z(start) + m * (z(p) - g0)));
  out.front() = start, out.back() = end;
  return out;
}

}  // namespace celkit::tween
