#include <celkit/tween/stroke_deformation.h>

#include <cmath>

#include <opencv2/core.hpp>

namespace celkit::tween {
namespace {

cv::Point2d turned(cv::Point2d p, cv::Point2d about, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const cv::Point2d d = p - about;
  return about + cv::Point2d(c * d.x - s * d.y, s * d.x + c * d.y);
}

}  // namespace

double direction(cv::Point2d p, cv::Point2d q) { return std::atan2(q.y - p.y, q.x - p.x); }

double angle_difference(double a, double b) {
  double d = std::remainder(a - b, 2 * CV_PI);
  if (d <= -CV_PI) d += 2 * CV_PI;
  return d;
}

Polyline intrinsic_interpolation(const Polyline& a, const Polyline& b, double t, cv::Point2d start) {
  CV_Assert(a.size() == b.size() && a.size() >= 2);
  const std::size_t n = a.size();
  Polyline out{start};
  double heading = direction(a[0], a[1]);
  heading += t * angle_difference(direction(b[0], b[1]), heading);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (i > 0) {
      const double turn_a = angle_difference(direction(a[i], a[i + 1]), direction(a[i - 1], a[i]));
      const double turn_b = angle_difference(direction(b[i], b[i + 1]), direction(b[i - 1], b[i]));
      heading += turn_a + t * angle_difference(turn_b, turn_a);
    }
    const double length = (1 - t) * cv::norm(a[i + 1] - a[i]) + t * cv::norm(b[i + 1] - b[i]);
    out.push_back(out.back() + length * cv::Point2d(std::cos(heading), std::sin(heading)));
  }
  return out;
}

namespace {

// Turned and scaled about the first point so that curve[k] lands on `target`.
Polyline fit_point(const Polyline& curve, std::size_t k, cv::Point2d target) {
  const cv::Point2d a = curve.front(), i = curve[k];
  const double reach = cv::norm(i - a), wanted = cv::norm(target - a);
  if (reach < 1e-9 || wanted < 1e-9) return curve;
  const double angle = angle_difference(direction(a, target), direction(a, i)), scale = wanted / reach;
  Polyline out = curve;
  for (auto& p : out) p = a + scale * (turned(p, a, angle) - a);
  return out;
}

}  // namespace

Polyline curve_fit(const Polyline& curve, cv::Point2d end) {
  Polyline out = fit_point(curve, curve.size() - 1, end);
  out.back() = end;
  return out;
}

Polyline closed_curve_fit(const Polyline& curve, cv::Point2d middle) {
  Polyline out = fit_point(curve, curve.size() / 2, middle);
  const std::vector<double> s = arc_lengths(out);
  const cv::Point2d gap = out.front() - out.back();
  for (std::size_t k = 0; k < out.size(); ++k) out[k] += (s.back() > 0 ? s[k] / s.back() : 1.0) * gap;
  out.back() = out.front();
  return out;
}

Polyline tangent_warp(const Polyline& curve, double start_direction, double end_direction) {
  const std::size_t n = curve.size();
  if (n < 3) return curve;
  const double a = angle_difference(start_direction, direction(curve[0], curve[1]));
  const double b = angle_difference(end_direction, direction(curve[n - 2], curve[n - 1]));
  const std::vector<double> s = arc_lengths(curve);
  if (s.back() <= 0) return curve;
  Polyline out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double u = CV_PI * s[k] / (2 * s.back());
    const double ra = a * std::cos(u) * std::cos(u), rb = b * std::sin(u) * std::sin(u);
    out[k] = turned(curve[k], curve.front(), ra) + (turned(curve[k], curve.back(), rb) - curve[k]);
  }
  out.front() = curve.front(), out.back() = curve.back();
  return out;
}

}  // namespace celkit::tween
