#include <celkit/core/polyline.h>

#include <algorithm>
#include <cmath>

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

}  // namespace celkit
