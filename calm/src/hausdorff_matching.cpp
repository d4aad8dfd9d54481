#include <celkit/calm/hausdorff_matching.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>
#include <map>
#include <optional>

#include <opencv2/core.hpp>

#include <celkit/core/chamfer.h>

namespace celkit::calm {
namespace {

struct Sampled {
  int id = 0;
  Polyline line;    // the stroke's own vertices
  Polyline points;  // sampled densely
  cv::Rect2d box;
};

std::vector<Sampled> sampled_strokes(const StrokeGraph& g, double spacing) {
  std::vector<Sampled> out;
  for (const Stroke& s : g.strokes) {
    Sampled k;
    k.id = s.id;
    k.line = stroke_polyline(s);
    k.points = sample_polyline(k.line, spacing);
    double x0 = k.points[0].x, x1 = x0, y0 = k.points[0].y, y1 = y0;
    for (const auto& p : k.points) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    k.box = cv::Rect2d(x0, y0, x1 - x0, y1 - y0);
    out.push_back(std::move(k));
  }
  return out;
}

// A lower bound of both directed distances: every point of one is at least this far from the
// other's bounding box.
double box_gap(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double dx = std::max({0.0, b.x - (a.x + a.width), a.x - (b.x + b.width)});
  const double dy = std::max({0.0, b.y - (a.y + a.height), a.y - (b.y + b.height)});
  return std::hypot(dx, dy);
}

// `whole` with the stretch of `partner` between the points nearest whole's two ends, or nothing
// if that stretch is under a pixel (the stroke crosses the partner) or too far.
std::optional<std::array<double, 5>> stretch_pair(const Sampled& whole, const Sampled& partner, double spacing,
                                                  double limit) {
  const double from = nearest_position(partner.line, whole.line.front());
  const double to = nearest_position(partner.line, whole.line.back());
  const Polyline piece = polyline_piece(partner.line, from, to);
  if (arc_length(piece) < 1.0 && arc_length(whole.line) >= 1.0) return std::nullopt;
  const double measure = correspondence_measure(whole.points, sample_polyline(piece, spacing));
  if (measure > limit * limit) return std::nullopt;
  return std::array<double, 5>{0.0, whole.line.size() - 1.0, from, to, measure};
}

struct BestPartners {
  std::vector<std::pair<int, double>> of_one, of_two;  // per stroke: its partner's index (or -1), measure
};

// For each stroke of either frame, its best partner in the other by the measure, which is
// symmetric, so each pair is measured once for both directions. A pair is skipped when its
// bounding boxes are too far apart to beat what both its strokes already have.
BestPartners best_partners(const std::vector<Sampled>& one, const std::vector<Sampled>& two, double limit) {
  BestPartners best{std::vector<std::pair<int, double>>(one.size(), {-1, limit * limit}),
                    std::vector<std::pair<int, double>>(two.size(), {-1, limit * limit})};
  for (std::size_t i = 0; i < one.size(); ++i) {
    for (std::size_t j = 0; j < two.size(); ++j) {
      const double gap = box_gap(one[i].box, two[j].box);
      if (gap * gap >= std::max(best.of_one[i].second, best.of_two[j].second)) continue;
      const double m = correspondence_measure(one[i].points, two[j].points);
      if (m < best.of_one[i].second) best.of_one[i] = {static_cast<int>(j), m};
      if (m < best.of_two[j].second) best.of_two[j] = {static_cast<int>(i), m};
    }
  }
  return best;
}

}  // namespace

double directed_hausdorff(const Polyline& a, const Polyline& b) {
  double worst = 0;
  for (const auto& p : a) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& q : b) {
      const cv::Point2d d = p - q;
      nearest = std::min(nearest, d.x * d.x + d.y * d.y);
      if (nearest <= worst) break;  // this point cannot raise the maximum
    }
    worst = std::max(worst, nearest);
  }
  return std::sqrt(worst);
}

double correspondence_measure(const Polyline& a, const Polyline& b) {
  return directed_hausdorff(a, b) * directed_hausdorff(b, a);
}

std::vector<StrokeCorrespondence> match_strokes(const StrokeGraph& deformed_1, const StrokeGraph& frame_2,
                                                const MatchingLimits& limits) {
  const std::vector<Sampled> one = sampled_strokes(deformed_1, limits.sample_spacing);
  const std::vector<Sampled> two = sampled_strokes(frame_2, limits.sample_spacing);
  // The best partner is chosen by the paper's measure on whole strokes (under a generous bound:
  // a short stroke along a long one measures its own distance times the long one's overhang).
  const double search = 8 * limits.max_distance;
  std::map<std::pair<int, int>, StrokeCorrespondence> pairs;  // by indices (frame 1, frame 2)
  const BestPartners best = best_partners(one, two, search);
  const auto& forward = best.of_one;
  for (std::size_t i = 0; i < one.size(); ++i) {
    if (forward[i].first < 0) continue;
    const Sampled& b = two[forward[i].first];
    if (const auto s = stretch_pair(one[i], b, limits.sample_spacing, limits.max_distance))
      pairs[{static_cast<int>(i), forward[i].first}] = {one[i].id, b.id, (*s)[0], (*s)[1], (*s)[2], (*s)[3], (*s)[4]};
  }
  const auto& backward = best.of_two;
  for (std::size_t j = 0; j < backward.size(); ++j) {
    if (backward[j].first < 0 || pairs.count({backward[j].first, static_cast<int>(j)})) continue;
    const Sampled& a = one[backward[j].first];
    const auto s = stretch_pair(two[j], a, limits.sample_spacing, limits.max_distance);
    if (!s) continue;
    // a's stretch runs forward; b's (whole) runs as a's did.
    const bool flip = (*s)[2] > (*s)[3];
    StrokeCorrespondence c{a.id, two[j].id, std::min((*s)[2], (*s)[3]), std::max((*s)[2], (*s)[3]), (*s)[0], (*s)[1], (*s)[4]};
    if (flip) std::swap(c.b_from, c.b_to);
    pairs[{backward[j].first, static_cast<int>(j)}] = c;
  }
  std::vector<StrokeCorrespondence> out;
  for (const auto& [key, c] : pairs) out.push_back(c);
  return out;
}

}  // namespace celkit::calm
