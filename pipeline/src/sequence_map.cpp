#include <celkit/pipeline/sequence_map.h>

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace celkit::pipeline {
namespace {

constexpr int kSize = 900, kMargin = 60;
const cv::Scalar kPaper(248, 248, 244), kDot(150, 150, 150), kWalk(40, 90, 200), kStart(30, 170, 60),
    kEnd(210, 40, 40), kFilled(245, 140, 20), kUnfilled(220, 20, 20), kInk(40, 40, 40);

}  // namespace

cv::Mat sequence_map(const CharacterLibrary& library, const resequence::Embedding& embedding, const std::vector<int>& walk,
                     const std::vector<int>& stops, const std::vector<MapJump>& jumps) {
  const auto& p = embedding.position;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const cv::Point2d& q : p) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  const double span = std::max({x1 - x0, y1 - y0, 1e-9});
  const double scale = (kSize - 2 * kMargin) / span;
  const int width = static_cast<int>((x1 - x0) * scale) + 2 * kMargin, height = static_cast<int>((y1 - y0) * scale) + 2 * kMargin;
  cv::Mat map(std::max(height, 200), std::max(width, 200), CV_8UC3, kPaper);
  const auto at = [&](int i) { return cv::Point(kMargin + static_cast<int>((p[i].x - x0) * scale), kMargin + static_cast<int>((p[i].y - y0) * scale)); };
  for (std::size_t i = 0; i < p.size(); ++i)
    cv::circle(map, at(static_cast<int>(i)), 4, kDot, library.unusable(i).empty() ? cv::FILLED : 1, cv::LINE_AA);
  for (std::size_t s = 1; s < walk.size(); ++s) cv::line(map, at(walk[s - 1]), at(walk[s]), kWalk, 2, cv::LINE_AA);
  for (const MapJump& j : jumps) {
    const cv::Scalar colour = j.filled ? kFilled : kUnfilled;
    cv::line(map, at(j.a), at(j.b), colour, 4, cv::LINE_AA);
    const std::string label = j.filled ? "+" + std::to_string(j.inbetweens) : "!";
    cv::putText(map, label, (at(j.a) + at(j.b)) / 2 + cv::Point(6, -6), cv::FONT_HERSHEY_SIMPLEX, 0.6, colour, 2, cv::LINE_AA);
  }
  for (std::size_t s = 0; s < stops.size(); ++s) {
    const cv::Scalar colour = s == 0 ? kStart : s + 1 == stops.size() ? kEnd : kWalk;
    cv::circle(map, at(stops[s]), 8, colour, cv::FILLED, cv::LINE_AA);
    cv::putText(map, library.stem(stops[s]), at(stops[s]) + cv::Point(10, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, kInk, 1,
                cv::LINE_AA);
  }
  return map;
}

}  // namespace celkit::pipeline
