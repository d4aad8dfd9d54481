// The frame index of a library (resequence/frame_index.h) at 1,000 and 10,000 frames: the kid's
// 61 true masks repeated with a random shift of up to 6 px and a turn of up to 2 degrees. The
// bounded index (lower bounds for every pair, exact distances only where a bound cannot rule
// them out) against exact distances for every pair in the same run, with the share of the
// neighbours both find; the shapes and the Isomap embedding timed beside it.
#include <cstdio>
#include <random>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include <celkit/core/image_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/resequence/frame_index.h>
#include <celkit/resequence/isomap_embedding.h>

#include "median_reporter.h"

namespace {

using namespace celkit;
using namespace celkit::resequence;

const std::vector<cv::Mat>& kid_masks() {
  static const std::vector<cv::Mat> masks = [] {
    std::vector<cv::Mat> m;
    for (int i = 0; i <= 60; ++i) {
      char name[64];
      std::snprintf(name, sizeof name, "/kid/scanned/truth/frame_%04d.png", i);
      m.push_back(mask_from_image(read_image(std::string(CELKIT_DATA_DIR) + name)));
    }
    return m;
  }();
  return masks;
}

cv::Mat jittered(std::size_t i) {
  std::mt19937 random(static_cast<unsigned>(i));
  std::uniform_real_distribution<double> shift(-6, 6), turn(-2, 2);
  const cv::Mat& mask = kid_masks()[i % kid_masks().size()];
  cv::Mat rotation = cv::getRotationMatrix2D(cv::Point2f(mask.cols / 2.f, mask.rows / 2.f), turn(random), 1.0);
  rotation.at<double>(0, 2) += shift(random), rotation.at<double>(1, 2) += shift(random);
  cv::Mat out;
  cv::warpAffine(mask, out, rotation, mask.size(), cv::INTER_NEAREST);
  return out;
}

struct Library {
  ShapeFrame frame;
  std::vector<SilhouetteShape> shapes;
};

ShapeFrame library_frame() {
  cv::Rect bounds = cv::boundingRect(kid_masks()[0]);
  for (const auto& m : kid_masks()) bounds |= cv::boundingRect(m);
  return shape_frame(bounds + cv::Size(12, 12) - cv::Point(6, 6));
}

const Library& library(std::size_t n) {
  static std::map<std::size_t, Library> made;
  if (!made.count(n)) {
    Library& l = made[n];
    l.frame = library_frame();
    l.shapes.resize(n);
    for (std::size_t i = 0; i < n; ++i) l.shapes[i] = silhouette_shape(jittered(i), l.frame);
  }
  return made.at(n);
}

void BM_Shapes(benchmark::State& state) {
  const ShapeFrame frame = library_frame();
  std::vector<cv::Mat> masks;
  for (std::size_t i = 0; i < 100; ++i) masks.push_back(jittered(i));
  for (auto _ : state)
    for (const auto& m : masks) benchmark::DoNotOptimize(silhouette_shape(m, frame));
  state.SetLabel("100 shapes at 576x1008");
}

std::map<std::size_t, FrameIndex> indices;

void BM_IndexBounded(benchmark::State& state) {
  const Library& l = library(state.range(0));
  for (auto _ : state) indices[state.range(0)] = index_frames(l.shapes, l.frame);
  state.SetLabel(std::to_string(indices[state.range(0)].exact_distances) + " exact distances, " +
                 std::to_string(indices[state.range(0)].exact_frames) + " frames proven exact");
}

FrameIndex all_pairs;

void BM_IndexAllPairs(benchmark::State& state) {
  const Library& l = library(state.range(0));
  IndexOptions options;
  options.max_candidates = static_cast<int>(state.range(0));
  for (auto _ : state) all_pairs = index_frames(l.shapes, l.frame, options);
}

void BM_Isomap(benchmark::State& state) {
  const Library& l = library(state.range(0));
  const NeighbourGraph graph = symmetric_graph(index_frames(l.shapes, l.frame));
  for (auto _ : state) benchmark::DoNotOptimize(isomap_embedding(graph));
}

BENCHMARK(BM_Shapes)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_IndexBounded)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_IndexAllPairs)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_Isomap)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);

// The share of the all-pairs neighbours (by distance) that the bounded index found.
double recall(const FrameIndex& bounded, const FrameIndex& exact) {
  std::size_t found = 0, total = 0;
  for (std::size_t i = 0; i < exact.neighbours.size(); ++i) {
    const double kth = exact.neighbours[i].back().distance;
    for (const Neighbour& n : bounded.neighbours[i]) found += n.distance <= kth + 1e-9;
    total += exact.neighbours[i].size();
  }
  return static_cast<double>(found) / total;
}

}  // namespace

int main(int argc, char** argv) {
  const auto m = run_benchmarks_for_medians(argc, argv);
  if (m.count("BM_IndexBounded/1000") && m.count("BM_IndexAllPairs/1000")) {
    std::printf("1,000 frames: bounded index %.0f ms, all pairs exact %.0f ms: %.1fx faster; neighbours found %.4f\n",
                m.at("BM_IndexBounded/1000"), m.at("BM_IndexAllPairs/1000"),
                m.at("BM_IndexAllPairs/1000") / m.at("BM_IndexBounded/1000"), recall(indices[1000], all_pairs));
  }
  if (m.count("BM_IndexBounded/10000") && m.count("BM_IndexBounded/1000"))
    std::printf("10,000 frames: bounded index %.0f ms (%.0fx the 1,000-frame time for 100x the pairs)\n",
                m.at("BM_IndexBounded/10000"), m.at("BM_IndexBounded/10000") / m.at("BM_IndexBounded/1000"));
  if (m.count("BM_Shapes"))
    std::printf("shapes: %.1f ms a frame\n", m.at("BM_Shapes") / 100);
  return 0;
}
