// vectorization_overlay (evaluate_vectorization.h): the scores of `celkit eval vectorize` as a
// picture.
#include <celkit/pipeline/evaluate_vectorization.h>

#include <opencv2/imgproc.hpp>

#include <celkit/pipeline/layer_preview.h>
#include <celkit/pipeline/preview.h>

namespace celkit::pipeline {
namespace {

const cv::Scalar kTruthLine(150, 150, 150), kFound(20, 160, 60), kMissed(255, 140, 0), kWrong(220, 30, 30);

cv::Point pixel(cv::Point2d p) { return {cvRound(p.x), cvRound(p.y)}; }

// True points: green where celkit has one within the radius, an orange ring where it has none.
void draw_truth_points(cv::Mat& picture, const std::vector<cv::Point2d>& points, const std::vector<bool>& found,
                       int radius) {
  for (std::size_t i = 0; i < points.size(); ++i)
    cv::circle(picture, pixel(points[i]), radius, found[i] ? kFound : kMissed, found[i] ? 1 : 2, cv::LINE_AA);
}

}  // namespace

cv::Mat vectorization_overlay(const cv::Mat& scan, const VectorizationComparison& c) {
  cv::Mat picture = to_display(scan);
  cv::addWeighted(picture, 0.25, cv::Mat(picture.size(), picture.type(), cv::Scalar(255, 255, 255)), 0.75, 0, picture);
  draw_polylines(picture, c.expected.polylines, kTruthLine, 3, false);
  for (const auto& s : c.graph.strokes) draw_polylines(picture, {stroke_polyline(s)}, layer_colour(s.id + 1), 1, false);
  const auto [junctions, ends] = graph_points(c.graph);
  const int ring = std::max(3, cvRound(c.options.radius));
  const PointMatch j = match_points(junctions, c.expected.junctions, c.options.radius);
  const PointMatch e = match_points(ends, c.expected.ends, c.options.radius);
  draw_truth_points(picture, c.expected.junctions, j.truth, ring);
  draw_truth_points(picture, c.expected.ends, e.truth, ring - 1);
  for (std::size_t i = 0; i < junctions.size(); ++i)
    if (!j.predicted[i]) cv::drawMarker(picture, pixel(junctions[i]), kWrong, cv::MARKER_TILTED_CROSS, 2 * ring, 1);
  for (std::size_t i = 0; i < ends.size(); ++i)
    if (!e.predicted[i]) cv::circle(picture, pixel(ends[i]), ring - 1, kWrong, 1, cv::LINE_AA);
  return picture;
}

}  // namespace celkit::pipeline
