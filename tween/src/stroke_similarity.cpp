#include <celkit/tween/stroke_similarity.h>

#include <cmath>
#include <complex>

#include <opencv2/core.hpp>

namespace celkit::tween {
namespace {

double quad_area(cv::Point2d p, cv::Point2d q, cv::Point2d r, cv::Point2d s) {
  // Shoelace for p q r s; a self-crossing quad (the strokes cross) counts both halves' size.
  const double twice = (p.x * q.y - q.x * p.y) + (q.x * r.y - r.x * q.y) + (r.x * s.y - s.x * r.y) + (s.x * p.y - p.x * s.y);
  return 0.5 * std::abs(twice);
}

cv::Point2d sample(const StrokeShape& s, int i, bool reversed) {
  return s.samples[static_cast<std::size_t>(reversed ? kShapeSamples - 1 - i : i)];
}

}  // namespace

StrokeShape stroke_shape(const Polyline& line) { return {resample(line, kShapeSamples), arc_length(line)}; }

double stroke_similarity(const StrokeShape& a, const StrokeShape& b, bool reversed) {
  const double la = a.length, lb = b.length;
  if (la + lb <= 0) return 0;
  // The similarity z -> m z + c (complex numbers) taking B's ends onto A's.
  using C = std::complex<double>;
  const auto z = [](cv::Point2d p) { return C(p.x, p.y); };
  const C a0 = z(a.samples.front()), a1 = z(a.samples.back());
  const C b0 = z(sample(b, 0, reversed)), b1 = z(sample(b, kShapeSamples - 1, reversed));
  const bool closed = std::abs(b1 - b0) < 1e-9 || std::abs(a1 - a0) < 1e-9;
  const C m = closed ? C(1, 0) : (a1 - a0) / (b1 - b0);
  const C c = a0 - m * b0;
  const auto aligned = [&](int i) {
    const C q = m * z(sample(b, i, reversed)) + c;
    return cv::Point2d(q.real(), q.imag());
  };
  double area = 0;
  cv::Point2d previous = aligned(0);
  for (int i = 0; i + 1 < kShapeSamples; ++i) {
    const cv::Point2d next = aligned(i + 1);
    area += quad_area(a.samples[i], a.samples[i + 1], next, previous);
    previous = next;
  }
  const double el = la - lb;
  return (area + el * el) / ((la + lb) * (la + lb));
}

double stroke_similarity(const Polyline& a, const Polyline& b) { return stroke_similarity(stroke_shape(a), stroke_shape(b)); }

double stroke_displacement(const StrokeShape& a, const StrokeShape& b, bool reversed) {
  const double sum = a.length + b.length;
  double d = 0;
  for (int i = 0; i < kShapeSamples; ++i) d += cv::norm(a.samples[i] - sample(b, i, reversed));
  d /= kShapeSamples;
  return sum > 0 ? (d / sum) * (d / sum) : (d > 0 ? 1e9 : 0.0);
}

}  // namespace celkit::tween
