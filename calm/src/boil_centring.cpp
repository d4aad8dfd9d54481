#include <celkit/calm/boil_centring.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <opencv2/core.hpp>

#include <celkit/core/chamfer.h>
#include <celkit/core/error.h>
#include <celkit/core/median.h>
#include <celkit/core/nearest_points.h>
#include <celkit/core/polyline.h>

namespace celkit::calm {
namespace {

constexpr double kSampleSpacing = 0.5;  // px between the points a frame's strokes are snapped onto
constexpr double kThicknessReachPx = 3.0;  // a frame's line this near a carried vertex gives it a thickness

// Points along a frame's strokes, with the line's thickness at each.
struct StrokeSamples {
  std::vector<cv::Point2d> points;
  std::vector<double> thickness;
};

StrokeSamples stroke_samples(const StrokeGraph& g) {
  StrokeSamples out;
  for (const Stroke& s : g.strokes) {
    const Polyline line = stroke_polyline(s);
    const std::vector<double> widths = stroke_thickness(s);
    std::vector<double> sampled;
    const int count = std::max(2, static_cast<int>(std::ceil(arc_length(line) / kSampleSpacing)) + 1);
    const Polyline points = resample(line, count, &widths, &sampled);
    out.points.insert(out.points.end(), points.begin(), points.end());
    out.thickness.insert(out.thickness.end(), sampled.begin(), sampled.end());
  }
  return out;
}

// Where frame j has each of `points`: the field's position, or the nearest point of frame j's
// strokes where one lies within `snap_px` of it. `thickness` gets frame j's line thickness there,
// or 0 where nothing was in reach.
std::vector<cv::Point2d> carried_onto(const std::vector<cv::Point2d>& points, const MotionField& field,
                                      const StrokeGraph& frame_j, double snap_px, std::vector<double>& thickness) {
  std::vector<cv::Point2d> carried(points.size());
  thickness.assign(points.size(), 0.0);
  for (std::size_t q = 0; q < points.size(); ++q) carried[q] = field(points[q]);
  if (frame_j.strokes.empty() || carried.empty()) return carried;
  const StrokeSamples samples = stroke_samples(frame_j);
  const std::vector<NearestPoints::Hit> hits = NearestPoints(samples.points).nearest(carried);
  const double reach = std::max(snap_px, kThicknessReachPx);
  for (std::size_t q = 0; q < carried.size(); ++q) {
    if (hits[q].distance > reach) continue;
    thickness[q] = samples.thickness[hits[q].index];
    if (hits[q].distance <= snap_px) carried[q] = samples.points[hits[q].index];
  }
  return carried;
}

}  // namespace

std::pair<int, int> centring_window(int frame_count, int k, int radius) {
  const int first = std::max(0, std::min(k - radius, frame_count - 1 - 2 * radius));
  return {first, std::min(frame_count - 1, first + 2 * radius)};
}

std::vector<double> centring_weights(const std::vector<double>& taus) {
  if (std::set<double>(taus.begin(), taus.end()).size() < 2) throw InputError("boil centring: fewer than two frames");
  cv::Mat basis(static_cast<int>(taus.size()), 2, CV_64F);
  for (int j = 0; j < basis.rows; ++j) basis.at<double>(j, 0) = 1, basis.at<double>(j, 1) = taus[j];
  const cv::Mat solution = (basis.t() * basis).inv(cv::DECOMP_LU) * basis.t();
  return solution.row(0);
}

StrokeGraph centre_on_boil(const std::vector<StrokeGraph>& frames, int k, int radius, const MotionOptions& motion,
                           double snap_px) {
  const auto [first, last] = centring_window(static_cast<int>(frames.size()), k, radius);
  if (last - first < 2) return frames[k];
  std::vector<double> taus;
  for (int j = first; j <= last; ++j) taus.push_back(j - k);
  const std::vector<double> weights = centring_weights(taus);
  const StrokeGraph& frame = frames[k];
  // The fitted displacement of every node and every vertex, summed over the frames, and the
  // thickness every frame gives each vertex.
  std::vector<cv::Point2d> node_move(frame.nodes.size(), cv::Point2d(0, 0));
  std::vector<std::vector<cv::Point2d>> vertex_move;
  std::vector<cv::Point2d> vertices;  // every stroke's vertices, in order
  std::vector<std::vector<double>> widths;
  for (const Stroke& s : frame.strokes) {
    vertex_move.emplace_back(s.points.size(), cv::Point2d(0, 0));
    for (const StrokeVertex& v : s.points) vertices.push_back(v.position), widths.push_back({v.thickness});
  }
  std::vector<double> thickness;
  for (int j = first; j <= last; ++j) {
    if (j == k) continue;
    const double w = weights[j - first];
    const MotionField field = extract_motion(frame, frames[j], motion);
    for (std::size_t n = 0; n < frame.nodes.size(); ++n) {
      const cv::Point2d at = frame.nodes[n].position;
      node_move[n] += w * (field(at) - at);
    }
    const std::vector<cv::Point2d> carried = carried_onto(vertices, field, frames[j], snap_px, thickness);
    std::size_t q = 0;
    for (std::size_t si = 0; si < frame.strokes.size(); ++si) {
      const auto& points = frame.strokes[si].points;
      for (std::size_t i = 0; i < points.size(); ++i, ++q) {
        const cv::Point2d to = i == 0 || i + 1 == points.size() ? field(points[i].position) : carried[q];
        vertex_move[si][i] += w * (to - points[i].position);
        if (thickness[q] > 0) widths[q].push_back(thickness[q]);
      }
    }
  }
  StrokeGraph out = frame;
  for (std::size_t n = 0; n < out.nodes.size(); ++n) out.nodes[n].position += node_move[n];
  std::size_t q = 0;
  for (std::size_t si = 0; si < out.strokes.size(); ++si)
    for (std::size_t i = 0; i < out.strokes[si].points.size(); ++i, ++q) {
      StrokeVertex& v = out.strokes[si].points[i];
      v.position += vertex_move[si][i];
      v.thickness = upper_median(widths[q]);  // of the thicknesses the frames gave it, its own among them
    }
  return out;
}

}  // namespace celkit::calm
