#include <celkit/pipeline/calm_baselines.h>

#include <algorithm>
#include <map>
#include <memory>

#include <celkit/core/chamfer.h>
#include <celkit/core/nearest_points.h>

namespace celkit::pipeline {
std::vector<StrokeGraph> neighbourhood_averaging(const std::vector<StrokeGraph>& frames) {
  std::vector<std::unique_ptr<NearestPoints>> nearest;
  std::vector<std::vector<cv::Point2d>> samples(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    for (const Stroke& s : frames[i].strokes) {
      const auto sampled = sample_polyline(stroke_polyline(s), 0.5);
      samples[i].insert(samples[i].end(), sampled.begin(), sampled.end());
    }
    nearest.push_back(samples[i].empty() ? nullptr : std::make_unique<NearestPoints>(samples[i]));
  }
  std::vector<StrokeGraph> out = frames;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    std::vector<cv::Point2d> vertices;
    for (const Stroke& s : frames[i].strokes)
      for (const auto& v : s.points) vertices.push_back(v.position);
    std::vector<cv::Point2d> sum = vertices;
    std::vector<int> count(vertices.size(), 1);
    for (std::size_t j : {i - 1, i + 1}) {
      if (j >= frames.size() || !nearest[j] || vertices.empty()) continue;  // i - 1 wraps past 0
      const auto hits = nearest[j]->nearest(vertices);
      for (std::size_t k = 0; k < hits.size(); ++k) sum[k] += samples[j][hits[k].index], ++count[k];
    }
    std::size_t k = 0;
    for (Stroke& s : out[i].strokes)
      for (auto& v : s.points) v.position = sum[k] / count[k], ++k;
    std::map<int, cv::Point2d> ends;  // a node moves with its strokes' ends
    for (const Stroke& s : out[i].strokes) ends[s.from] = s.points.front().position, ends[s.to] = s.points.back().position;
    for (StrokeNode& n : out[i].nodes)
      if (ends.count(n.id)) n.position = ends[n.id];
  }
  return out;
}

std::vector<cv::Mat> temporal_median(const std::vector<cv::Mat>& grey, int window) {
  const int n = static_cast<int>(grey.size());
  std::vector<cv::Mat> out;
  std::vector<std::uint8_t> values;
  for (int i = 0; i < n; ++i) {
    const int w = std::min(window, n);
    const int lo = std::clamp(i - w / 2, 0, n - w);
    cv::Mat median(grey[0].size(), CV_8U);
    for (int y = 0; y < median.rows; ++y) {
      for (int x = 0; x < median.cols; ++x) {
        values.clear();
        for (int k = lo; k < lo + w; ++k) values.push_back(grey[k].at<std::uint8_t>(y, x));
        std::nth_element(values.begin(), values.begin() + w / 2, values.end());
        median.at<std::uint8_t>(y, x) = values[w / 2];
      }
    }
    out.push_back(median);
  }
  return out;
}

}  // namespace celkit::pipeline
