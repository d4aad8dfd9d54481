// Temporal noise control's speed (issue 17: "<= 1 s per frame and reduction at 576x1008 on 2
// cores"): both passes on 15 of the kid's sketchy frames (the strokes vectorized beforehand), and
// one reduction drawn, per frame; against the two baselines of `celkit eval calm` in the same
// run: the paper's representative frames kept as drawn (no boil centring), neighbourhood
// averaging (strokes) and the temporal median of the rasters (w = 7). Also core's nearest-point
// search, which boil centring and neighbourhood averaging run on every frame pair, against
// OpenCV's randomized kd-tree (cv::flann::Index), which it replaced.
#include <celkit/calm/noise_control.h>
#include <celkit/core/chamfer.h>
#include <celkit/core/image_io.h>
#include <celkit/core/nearest_points.h>
#include <celkit/pipeline/calm_baselines.h>
#include <celkit/pipeline/calm_job.h>

#include <cstdio>
#include <filesystem>

#include <benchmark/benchmark.h>
#include <opencv2/flann.hpp>

#include "median_reporter.h"

namespace {
namespace fs = std::filesystem;
using namespace celkit;

constexpr int kFrames = 15;

const std::vector<fs::path>& paths() {
  static const std::vector<fs::path> p = [] {
    std::vector<fs::path> out;
    for (int i = 0; i < kFrames; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", i);
      out.push_back(fs::path(CELKIT_DATA_DIR) / "kid/sketchy/frames" / name);
    }
    return out;
  }();
  return p;
}

const std::vector<StrokeGraph>& strokes() {
  static const std::vector<StrokeGraph> s = pipeline::read_calm_frames(paths());
  return s;
}

void calm_frames(benchmark::State& state, int centring_radius) {
  calm::CalmOptions options;
  options.centring_radius = centring_radius;
  for (auto _ : state) {
    const calm::NoiseControl control(strokes(), options);
    for (int i = 0; i < kFrames; ++i) benchmark::DoNotOptimize(control.at(i, 1.0));
  }
}

void BM_Calm(benchmark::State& state) { calm_frames(state, calm::CalmOptions{}.centring_radius); }
void BM_CalmKeysAsDrawn(benchmark::State& state) { calm_frames(state, 0); }

void BM_NeighbourhoodAveraging(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::neighbourhood_averaging(strokes()));
}

void BM_TemporalMedian(benchmark::State& state) {
  static std::vector<cv::Mat> grey;
  if (grey.empty())
    for (const auto& p : paths()) grey.push_back(read_image(p));
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::temporal_median(grey, 7));
}

// Frame 1's strokes sampled every half pixel, and frame 0's vertices, the queries.
const std::pair<std::vector<cv::Point2d>, std::vector<cv::Point2d>>& search_case() {
  static const auto c = [] {
    std::pair<std::vector<cv::Point2d>, std::vector<cv::Point2d>> out;
    for (const Stroke& s : strokes()[1].strokes) {
      const auto points = sample_polyline(stroke_polyline(s), 0.5);
      out.first.insert(out.first.end(), points.begin(), points.end());
    }
    for (const Stroke& s : strokes()[0].strokes)
      for (const StrokeVertex& v : s.points) out.second.push_back(v.position);
    return out;
  }();
  return c;
}

void BM_NearestPoints(benchmark::State& state) {
  const auto& [points, queries] = search_case();
  for (auto _ : state) benchmark::DoNotOptimize(NearestPoints(points).nearest(queries));
}

void BM_FlannRandomizedTree(benchmark::State& state) {
  const auto& [points, queries] = search_case();
  cv::Mat data(static_cast<int>(points.size()), 2, CV_32F), q(static_cast<int>(queries.size()), 2, CV_32F);
  for (int i = 0; i < data.rows; ++i) data.at<float>(i, 0) = points[i].x, data.at<float>(i, 1) = points[i].y;
  for (int i = 0; i < q.rows; ++i) q.at<float>(i, 0) = queries[i].x, q.at<float>(i, 1) = queries[i].y;
  for (auto _ : state) {
    cv::flann::Index tree(data, cv::flann::KDTreeIndexParams(1));
    cv::Mat index, dist2;
    tree.knnSearch(q, index, dist2, 1, cv::flann::SearchParams(-1));
    benchmark::DoNotOptimize(index.data);
  }
}

BENCHMARK(BM_Calm)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_CalmKeysAsDrawn)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_NeighbourhoodAveraging)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_TemporalMedian)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_NearestPoints)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_FlannRandomizedTree)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  auto m = run_benchmarks_for_medians(argc, argv);
  if (m.count("BM_Calm") && m.count("BM_CalmKeysAsDrawn") && m.count("BM_NeighbourhoodAveraging") &&
      m.count("BM_TemporalMedian")) {
    std::printf("per 576x1008 frame, one reduction: calm %.1f ms, with the keys as drawn %.1f ms (calm %.2fx), "
                "neighbourhood averaging %.1f ms (calm %.1fx), temporal median %.1f ms (calm %.1fx)\n",
                m["BM_Calm"] / kFrames, m["BM_CalmKeysAsDrawn"] / kFrames, m["BM_Calm"] / m["BM_CalmKeysAsDrawn"],
                m["BM_NeighbourhoodAveraging"] / kFrames,
                m["BM_Calm"] / m["BM_NeighbourhoodAveraging"], m["BM_TemporalMedian"] / kFrames,
                m["BM_Calm"] / m["BM_TemporalMedian"]);
  }
  if (m.count("BM_NearestPoints") && m.count("BM_FlannRandomizedTree")) {
    std::printf("nearest points, %zu queries among %zu: celkit's single kd-tree %.2f ms, OpenCV's randomized kd-tree "
                "%.2f ms (%.2fx)\n", search_case().second.size(), search_case().first.size(), m["BM_NearestPoints"],
                m["BM_FlannRandomizedTree"], m["BM_FlannRandomizedTree"] / m["BM_NearestPoints"]);
  }
  benchmark::Shutdown();
  return 0;
}
