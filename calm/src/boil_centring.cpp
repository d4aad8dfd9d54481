#include <celkit/calm/boil_centring.h>

#include <algorithm>
#include <set>

#include <opencv2/core.hpp>

#include <celkit/core/chamfer.h>
#include <celkit/core/error.h>
#include <celkit/core/nearest_points.h>

namespace celkit::calm {
namespace {

constexpr double kSampleSpacing = 0.5;  // px between the points a frame's strokes are snapped onto

std::vector<cv::Point2d> stroke_samples(const StrokeGraph& g) {
  std::vector<cv::Point2d> out;
  for (const Stroke& s : g.strokes) {
    const std::vector<cv::Point2d> points = sample_polyline(stroke_polyline(s), kSampleSpacing);
    out.insert(out.end(), points.begin(), points.end());
  }
  return out;
}

// Where frame j has each of `points`: the field's position, or the nearest point of frame j's
// strokes where one lies within `snap_px` of it.
std::vector<cv::Point2d> carried_onto(const std::vector<cv::Point2d>& points, const MotionField& field,
                                      const StrokeGraph& frame_j, double snap_px) {
  std::vector<cv::Point2d> carried(points.size());
  for (std::size_t q = 0; q < points.size(); ++q) carried[q] = field(points[q]);
  if (snap_px <= 0 || frame_j.strokes.empty() || carried.empty()) return carried;
  const std::vector<cv::Point2d> samples = stroke_samples(frame_j);
  const std::vector<NearestPoints::Hit> hits = NearestPoints(samples).nearest(carried);
  for (std::size_t q = 0; q < carried.size(); ++q)
    if (hits[q].distance <= snap_px) carried[q] = samples[hits[q].index];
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
  // The fitted displacement of every node and every vertex, summed over the frames.
  std::vector<cv::Point2d> node_move(frame.nodes.size(), cv::Point2d(0, 0));
  std::vector<std::vector<cv::Point2d>> vertex_move;
  std::vector<cv::Point2d> interior;  // every stroke's interior vertices, in order
  for (const Stroke& s : frame.strokes) {
    vertex_move.emplace_back(s.points.size(), cv::Point2d(0, 0));
    for (std::size_t i = 1; i + 1 < s.points.size(); ++i) interior.push_back(s.points[i].position);
  }
  for (int j = first; j <= last; ++j) {
    if (j == k) continue;
    const double w = weights[j - first];
    const MotionField field = extract_motion(frame, frames[j], motion);
    for (std::size_t n = 0; n < frame.nodes.size(); ++n) {
      const cv::Point2d at = frame.nodes[n].position;
      node_move[n] += w * (field(at) - at);
    }
    const std::vector<cv::Point2d> carried = carried_onto(interior, field, frames[j], snap_px);
    std::size_t q = 0;
    for (std::size_t si = 0; si < frame.strokes.size(); ++si) {
      const auto& points = frame.strokes[si].points;
      for (std::size_t i = 0; i < points.size(); ++i) {
        const cv::Point2d to = i == 0 || i + 1 == points.size() ? field(points[i].position) : carried[q++];
        vertex_move[si][i] += w * (to - points[i].position);
      }
    }
  }
  StrokeGraph out = frame;
  for (std::size_t n = 0; n < out.nodes.size(); ++n) out.nodes[n].position += node_move[n];
  for (std::size_t si = 0; si < out.strokes.size(); ++si)
    for (std::size_t i = 0; i < out.strokes[si].points.size(); ++i)
      out.strokes[si].points[i].position += vertex_move[si][i];
  return out;
}

}  // namespace celkit::calm
