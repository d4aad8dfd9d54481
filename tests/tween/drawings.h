#pragma once
// Small stroke graphs with known geometry for the tween tests.
#include <cmath>
#include <functional>

#include <celkit/core/stroke_graph.h>

namespace celkit::tween::shapes {

// A small drawing: a Y of three curved strokes meeting at a junction, and a closed loop. The
// strokes differ in length, so that under scaling each is still most similar to its own image.
inline StrokeGraph drawing(const std::function<cv::Point2d(cv::Point2d)>& f) {
  StrokeGraph g;
  g.width = 400, g.height = 400;
  const cv::Point2d centre(200, 200);
  const std::vector<cv::Point2d> ends{{200, 140}, {300, 260}, {70, 300}};  // 60, 117, 164 px: unlike
  g.nodes.push_back({0, f(centre), {}});
  for (int k = 0; k < 3; ++k) {
    g.nodes.push_back({k + 1, f(ends[k]), {}});
    Stroke s;
    s.id = k, s.from = 0, s.to = k + 1;
    for (int i = 0; i <= 12; ++i) {
      const double u = i / 12.0;
      const cv::Point2d bend(-(ends[k] - centre).y, (ends[k] - centre).x);
      const cv::Point2d p = centre + u * (ends[k] - centre) + 0.25 * std::sin(CV_PI * u) * bend;
      s.points.push_back({f(p), 2.0 + u});
    }
    g.strokes.push_back(s);
  }
  g.nodes.push_back({4, f({120, 120}), {}});
  Stroke loop;
  loop.id = 3, loop.from = 4, loop.to = 4;
  for (int i = 0; i <= 16; ++i) {
    const double a = 2 * CV_PI * i / 16;
    loop.points.push_back({f(cv::Point2d(140 - 20 * std::cos(a), 120 + 15 * std::sin(a))), 1.5});
  }
  loop.points.back().position = loop.points.front().position;
  g.strokes.push_back(loop);
  g.order_strokes_ccw();
  return g;
}

}  // namespace celkit::tween::shapes
