#include <celkit/tween/stroke_deformation.h>

#include <cmath>
#include <complex>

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

namespace {

// The interpolated direction of the edge from vertex i to vertex j.
double tangent_at(const Polyline& a, const Polyline& b, double t, std::size_t i, std::size_t j) {
  const double da = direction(a[i], a[j]);
  return da + t * angle_difference(direction(b[i], b[j]), da);
}

}  // namespace

Polyline deform_stroke(const Polyline& a, const Polyline& b, double t, cv::Point2d start, cv::Point2d end) {
  const std::size_t n = a.size();
  const Polyline fitted = curve_fit(intrinsic_interpolation(a, b, t, start), end);
  return tangent_warp(fitted, tangent_at(a, b, t, 0, 1), tangent_at(a, b, t, n - 2, n - 1));
}

Polyline deform_closed_stroke(const Polyline& a, const Polyline& b, double t, cv::Point2d node, cv::Point2d node_a,
                              cv::Point2d node_b) {
  using C = std::complex<double>;
  const std::size_t n = a.size(), mid = n / 2;
  const C v0(a[mid].x - node_a.x, a[mid].y - node_a.y), v1(b[mid].x - node_b.x, b[mid].y - node_b.y);
  C vt = v0 + t * (v1 - v0);
  if (std::abs(v0) > 1e-9 && std::abs(v1) > 1e-9) {
    const C m = v1 / v0;
    vt = std::pow(std::abs(m), t) * std::polar(1.0, t * std::arg(m)) * v0;
  }
  const Polyline fitted = closed_curve_fit(intrinsic_interpolation(a, b, t, node), node + cv::Point2d(vt.real(), vt.imag()));
  return tangent_warp(fitted, tangent_at(a, b, t, 0, 1), tangent_at(a, b, t, n - 2, n - 1));
}

}  // namespace celkit::tween
