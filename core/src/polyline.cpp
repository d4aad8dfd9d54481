#include <celkit/core/polyline.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>

namespace celkit {

double arc_length(const Polyline& line) {
  double length = 0;
  for (std::size_t i = 1; i < line.size(); ++i) length += cv::norm(line[i] - line[i - 1]);
  return length;
}

std::vector<double> arc_lengths(const Polyline& line) {
  std::vector<double> s(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i) s[i] = s[i - 1] + cv::norm(line[i] - line[i - 1]);
  return s;
}

Polyline resample(const Polyline& line, int count, const std::vector<double>* values, std::vector<double>* out_values) {
  CV_Assert(line.size() >= 1 && count >= 2);
  const std::vector<double> s = arc_lengths(line);
  const double total = s.back();
  Polyline out;
  if (out_values) out_values->clear();
  std::size_t k = 0;
  for (int i = 0; i < count; ++i) {
    const double target = total * i / (count - 1);
    while (k + 2 < line.size() && s[k + 1] < target) ++k;
    const std::size_t j = std::min(k + 1, line.size() - 1);
    const double span = s[j] - s[k];
    const double f = span > 0 ? std::clamp((target - s[k]) / span, 0.0, 1.0) : 0.0;
    out.push_back(line[k] + f * (line[j] - line[k]));
    if (values && out_values) out_values->push_back((*values)[k] + f * ((*values)[j] - (*values)[k]));
  }
  out.front() = line.front(), out.back() = line.back();
  return out;
}

Polyline subdivide(const Polyline& line, int rounds, std::vector<double>* values) {
  Polyline p = line;
  for (int r = 0; r < rounds && p.size() >= 3; ++r) {
    Polyline q{p.front()};
    std::vector<double> v;
    if (values) v.push_back(values->front());
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      q.push_back(0.75 * p[i] + 0.25 * p[i + 1]);
      q.push_back(0.25 * p[i] + 0.75 * p[i + 1]);
      if (values) {
        v.push_back(0.75 * (*values)[i] + 0.25 * (*values)[i + 1]);
        v.push_back(0.25 * (*values)[i] + 0.75 * (*values)[i + 1]);
      }
    }
    q.push_back(p.back());
    if (values) v.push_back(values->back()), *values = std::move(v);
    p = std::move(q);
  }
  return p;
}

double angle_between(cv::Point2d a, cv::Point2d b) {
  return std::acos(std::clamp(a.dot(b) / std::max(1e-9, cv::norm(a) * cv::norm(b)), -1.0, 1.0));
}

double nearest_position(const Polyline& line, cv::Point2d p, double* distance) {
  double best = std::numeric_limits<double>::infinity(), position = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const cv::Point2d d = line[i + 1] - line[i];
    const double length2 = d.dot(d);
    const double f = length2 > 0 ? std::clamp((p - line[i]).dot(d) / length2, 0.0, 1.0) : 0.0;
    const cv::Point2d q = line[i] + f * d;
    const double gap = (p - q).dot(p - q);
    if (gap < best) best = gap, position = static_cast<double>(i) + f;
  }
  if (line.size() == 1) best = (p - line[0]).dot(p - line[0]);
  if (distance) *distance = std::sqrt(best);
  return position;
}

Polyline polyline_piece(const Polyline& line, double from, double to, const std::vector<double>* values,
                        std::vector<double>* piece_values) {
  const bool backwards = from > to;
  const double lo = std::clamp(std::min(from, to), 0.0, line.size() - 1.0);
  const double hi = std::clamp(std::max(from, to), 0.0, line.size() - 1.0);
  const auto at = [&](double position, const auto& of) {
    const std::size_t i = std::min(static_cast<std::size_t>(position), line.size() - 2);
    const double f = position - static_cast<double>(i);
    return (1 - f) * of(i) + f * of(i + 1);
  };
  const auto point = [&](std::size_t i) { return line[i]; };
  const auto value = [&](std::size_t i) { return (*values)[i]; };
  Polyline out{line.size() == 1 ? line[0] : at(lo, point)};
  std::vector<double> w;
  if (values) w.push_back(line.size() == 1 ? (*values)[0] : at(lo, value));
  for (std::size_t i = static_cast<std::size_t>(std::floor(lo)) + 1; static_cast<double>(i) < hi; ++i) {
    out.push_back(line[i]);
    if (values) w.push_back((*values)[i]);
  }
  out.push_back(line.size() == 1 ? line[0] : at(hi, point));
  if (values) w.push_back(line.size() == 1 ? (*values)[0] : at(hi, value));
  if (backwards) std::reverse(out.begin(), out.end()), std::reverse(w.begin(), w.end());
  if (piece_values) *piece_values = std::move(w);
  return out;
}

}  // namespace celkit
