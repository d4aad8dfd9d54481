#include <celkit/core/stroke_raster.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <celkit/core/rgba.h>

namespace celkit {
namespace {

constexpr int kShift = 4;  // sub-pixel bits of OpenCV's fixed point
constexpr double kScale = 1 << kShift;

cv::Point fixed(cv::Point2d p) { return {cvRound(p.x * kScale), cvRound(p.y * kScale)}; }

// OpenCV's fills include every pixel their edges touch, which widens a shape by about a pixel:
// the edges are drawn half a pixel inside, so a line of width w covers w pixels across.
constexpr double kEdgeTie = 0.5;

}  // namespace

cv::Mat render_strokes(const StrokeGraph& graph, cv::Size size) {
  cv::Mat ink(size, CV_8U, cv::Scalar(0));
  for (const auto& s : graph.strokes) {
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const auto& v = s.points[i];
      const double r = std::max(0.0, 0.5 * std::max(1.0, v.thickness) - kEdgeTie);
      cv::circle(ink, fixed(v.position), cvRound(r * kScale), 255, cv::FILLED, cv::LINE_8, kShift);
      if (i == 0) continue;
      const auto& u = s.points[i - 1];
      const cv::Point2d d = v.position - u.position;
      const double length = cv::norm(d);
      if (length <= 0) continue;
      const cv::Point2d n(-d.y / length, d.x / length);
      const double ru = std::max(0.0, 0.5 * std::max(1.0, u.thickness) - kEdgeTie);
      const cv::Point quad[4] = {fixed(u.position + ru * n), fixed(v.position + r * n), fixed(v.position - r * n),
                                 fixed(u.position - ru * n)};
      cv::fillConvexPoly(ink, quad, 4, 255, cv::LINE_8, kShift);
    }
  }
  return ink;
}

cv::Mat render_strokes_antialiased(const StrokeGraph& graph, cv::Size size, int samples) {
  if (samples <= 1) return render_strokes(graph, size);
  // Pixel centres at integers on both grids: x on the fine grid is (x + 0.5) * samples - 0.5.
  StrokeGraph fine = graph;
  for (Stroke& s : fine.strokes)
    for (StrokeVertex& v : s.points) {
      v.position = (v.position + cv::Point2d(0.5, 0.5)) * samples - cv::Point2d(0.5, 0.5);
      v.thickness *= samples;
    }
  cv::Mat coverage;
  cv::resize(render_strokes(fine, size * samples), coverage, size, 0, 0, cv::INTER_AREA);
  return coverage;
}

cv::Mat render_line_art(const StrokeGraph& graph) {
  cv::Mat coverage;
  render_strokes_antialiased(graph, {graph.width, graph.height}).convertTo(coverage, CV_32F, 1.0 / 255);
  if (graph.appearance.edge_blur_px > 0) cv::GaussianBlur(coverage, coverage, {0, 0}, graph.appearance.edge_blur_px);
  cv::Mat art;
  cv::Mat(1.0 - graph.appearance.darkness * coverage).convertTo(art, CV_8U, 255.0);
  return art;
}

cv::Mat line_art_grey(const cv::Mat& image) {
  const cv::Mat rgba = straight_rgba(image);
  cv::Mat grey(rgba.size(), CV_32F);
  for (int y = 0; y < grey.rows; ++y) {
    const cv::Vec4f* p = rgba.ptr<cv::Vec4f>(y);
    float* g = grey.ptr<float>(y);
    for (int x = 0; x < grey.cols; ++x) g[x] = (p[x][0] + p[x][1] + p[x][2]) / 3 * p[x][3] + 1 - p[x][3];
  }
  return grey;
}

}  // namespace celkit
