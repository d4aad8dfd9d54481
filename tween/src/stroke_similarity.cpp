#include "celkit/tween/stroke_similarity.h"

#include <cmath>
#include <complex>

#include <opencv2/core.hpp>

namespace celkit::tween {
namespace {

constexpr int kAreaSamples = 32;

double quad_area(cv::Point2d p, cv::Point2d q, cv::Point2d r, cv::Point2d s) {
  // Shoelace for p q r s; a self-crossing quad (the strokes cross) counts both halves' size.
  const double twice = (p.x * q.y - q.x * p.y) + (q.x * r.y - r.x * q.y) + (r.x * s.y - s.x * r.y) + (s.x * p.y - p.x * s.y);
  return 0.5 * std::abs(twice);
}

}  // namespace

double stroke_similarity(const Polyline& a, const Polyline& b) {
  const double la = arc_length(a), lb = arc_length(b);
  if (la + lb <= 0) return 0;
  Polyline pa = resample(a, kAreaSamples), pb = resample(b, kAreaSamples);
  // The similarity z -> m z + c (complex numbers) taking B's ends onto A's.
  using C = std::complex<double>;
  const auto z = [](cv::Point2d p) { return C(p.x, p.y); };
  const C a0 = z(pa.front()), a1 = z(pa.back()), b0 = z(pb.front()), b1 = z(pb.back());
  const bool closed = std::abs(b1 - b0) < 1e-9 || std::abs(a1 - a0) < 1e-9;
  const C m = closed ? C(1, 0) : (a1 - a0) / (b1 - b0);
  const C c = a0 - m * b0;
  for (auto& p : pb) {
    const C q = m * z(p) + c;
    p = {q.real(), q.imag()};
  }
  double area = 0;
  for (int i = 0; i + 1 < kAreaSamples; ++i) area += quad_area(pa[i], pa[i + 1], pb[i + 1], pb[i]);
  const double el = la - lb;
  return (area + el * el) / ((la + lb) * (la + lb));
}

}  // namespace celkit::tween
