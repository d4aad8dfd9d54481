// Vectorization speed (issue 5: "per 576x1008 key and per 1193x1193 jostc key, against the plain
// skeleton baseline in the same run; target <= 100 ms per 576x1008 key"; issue 13: <= 400 ms
// per 1193x1193 key), and a jostc rough key, which celkit vectorizes twice (as drawn, then
// consolidated, consolidation.h). Both start from the decoded scan: ink mask, thinning,
// tracing; celkit adds the cleanup and the stroke fitting.
#include <celkit/core/image_io.h>
#include <celkit/vectorize/ink_mask.h>
#include <celkit/vectorize/vectorizer.h>

#include <cstdio>
#include <filesystem>

#include <benchmark/benchmark.h>

#include "median_reporter.h"

namespace {
namespace fs = std::filesystem;
using namespace celkit;

const char* kScans[] = {"kid/lineart/frame_0000.png", "jostc/clean/raster/7-0.png", "jostc/rough/raster/20-0.png"};
constexpr int kCount = 3;

const cv::Mat& scan(int which) {
  static cv::Mat images[kCount];
  if (images[which].empty()) images[which] = read_image(fs::path(CELKIT_DATA_DIR) / kScans[which]);
  return images[which];
}

void BM_Celkit(benchmark::State& state) {
  const cv::Mat& image = scan(static_cast<int>(state.range(0)));
  std::size_t strokes = 0;
  for (auto _ : state) strokes = vectorize::vectorize_image(image).strokes.size();
  state.counters["strokes"] = static_cast<double>(strokes);
}

void BM_PlainSkeleton(benchmark::State& state) {
  const cv::Mat& image = scan(static_cast<int>(state.range(0)));
  std::size_t strokes = 0;
  for (auto _ : state) strokes = vectorize::plain_skeleton(vectorize::ink_mask(image)).strokes.size();
  state.counters["strokes"] = static_cast<double>(strokes);
}

BENCHMARK(BM_Celkit)->DenseRange(0, kCount - 1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_PlainSkeleton)->DenseRange(0, kCount - 1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  auto m = run_benchmarks_for_medians(argc, argv);
  for (int which = 0; which < kCount; ++which) {
    const std::string arg = "/" + std::to_string(which);
    if (!m.count("BM_Celkit" + arg) || !m.count("BM_PlainSkeleton" + arg)) continue;
    std::printf("%s (%dx%d): celkit %.1f ms, plain skeleton %.1f ms -> celkit takes %.2fx the baseline's time\n",
                kScans[which], scan(which).cols, scan(which).rows, m["BM_Celkit" + arg], m["BM_PlainSkeleton" + arg],
                m["BM_Celkit" + arg] / m["BM_PlainSkeleton" + arg]);
  }
  benchmark::Shutdown();
  return 0;
}
