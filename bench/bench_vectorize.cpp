// Vectorization speed (issue 5: "per 576x1008 key and per 1193x1193 jostc key, against the plain
// skeleton baseline in the same run; target <= 100 ms per 576x1008 key"; issue 13: <= 400 ms
// per 1193x1193 key), and a jostc rough key, which celkit vectorizes twice (as drawn, then
// consolidated, consolidation.h). Both start from the decoded scan: ink mask, thinning,
// tracing; celkit adds the cleanup and the stroke fitting.
#include <celkit/core/image_io.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/vectorize/ink_mask.h>
#include <celkit/vectorize/thinning.h>
#include <celkit/vectorize/vectorizer.h>

#include <cstdio>
#include <filesystem>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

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

// The same without the faint marks (faint_marks.h), which the vectorizer traced before them.
void BM_CelkitWithoutFaintMarks(benchmark::State& state) {
  const cv::Mat& image = scan(static_cast<int>(state.range(0)));
  vectorize::VectorizeOptions options;
  options.faint.enabled = false;
  std::size_t strokes = 0;
  for (auto _ : state) strokes = vectorize::vectorize_image(image, options).strokes.size();
  state.counters["strokes"] = static_cast<double>(strokes);
}

void BM_PlainSkeleton(benchmark::State& state) {
  const cv::Mat& image = scan(static_cast<int>(state.range(0)));
  std::size_t strokes = 0;
  for (auto _ : state) strokes = vectorize::plain_skeleton(vectorize::ink_mask(image)).strokes.size();
  state.counters["strokes"] = static_cast<double>(strokes);
}

// The thinning alone: celkit's, which evaluates only the ink, against OpenCV's, which it replaces
// and reproduces pixel for pixel (thinning.h).
void BM_Thinning(benchmark::State& state) {
  const cv::Mat ink = vectorize::ink_mask(scan(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(vectorize::thin_ink(ink).data);
}

void BM_OpenCvThinning(benchmark::State& state) {
  const cv::Mat ink = vectorize::ink_mask(scan(static_cast<int>(state.range(0)))) != 0;
  cv::Mat skeleton;
  for (auto _ : state) cv::ximgproc::thinning(ink, skeleton, cv::ximgproc::THINNING_GUOHALL);
}

// Drawing the vectorized key antialiased: celkit's coverage from the distance to the stroke's
// edge (stroke_raster.h), against the 4 x 4 supersampling it replaced (the strokes drawn at four
// times the size, then averaged).
const StrokeGraph& key(int which) {
  static StrokeGraph graphs[kCount];
  if (graphs[which].strokes.empty()) graphs[which] = vectorize::vectorize_image(scan(which));
  return graphs[which];
}

void BM_RenderCoverage(benchmark::State& state) {
  const StrokeGraph& g = key(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(render_strokes_antialiased(g, {g.width, g.height}).data);
}

void BM_RenderSupersampled(benchmark::State& state) {
  StrokeGraph fine = key(static_cast<int>(state.range(0)));
  constexpr int n = 4;
  for (Stroke& s : fine.strokes)
    for (StrokeVertex& v : s.points) v.position = (v.position + cv::Point2d(0.5, 0.5)) * n - cv::Point2d(0.5, 0.5), v.thickness *= n;
  const cv::Size size(fine.width, fine.height);
  cv::Mat coverage;
  for (auto _ : state) cv::resize(render_strokes(fine, size * n), coverage, size, 0, 0, cv::INTER_AREA);
}

BENCHMARK(BM_Celkit)->DenseRange(0, kCount - 1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_CelkitWithoutFaintMarks)->DenseRange(0, kCount - 1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_PlainSkeleton)->DenseRange(0, kCount - 1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_Thinning)->DenseRange(0, kCount - 1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_OpenCvThinning)->DenseRange(0, kCount - 1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_RenderCoverage)->DenseRange(0, kCount - 1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_RenderSupersampled)->DenseRange(0, kCount - 1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  auto m = run_benchmarks_for_medians(argc, argv);
  for (int which = 0; which < kCount; ++which) {
    const std::string arg = "/" + std::to_string(which);
    if (!m.count("BM_Celkit" + arg) || !m.count("BM_PlainSkeleton" + arg)) continue;
    std::printf("%s (%dx%d): celkit %.1f ms, plain skeleton %.1f ms -> celkit takes %.2fx the baseline's time\n",
                kScans[which], scan(which).cols, scan(which).rows, m["BM_Celkit" + arg], m["BM_PlainSkeleton" + arg],
                m["BM_Celkit" + arg] / m["BM_PlainSkeleton" + arg]);
    if (m.count("BM_CelkitWithoutFaintMarks" + arg))
      std::printf("  without the faint marks: %.1f ms -> they cost %.2fx\n", m["BM_CelkitWithoutFaintMarks" + arg],
                  m["BM_Celkit" + arg] / m["BM_CelkitWithoutFaintMarks" + arg]);
    if (m.count("BM_Thinning" + arg) && m.count("BM_OpenCvThinning" + arg))
      std::printf("  thinning alone: celkit %.1f ms, OpenCV's %.1f ms -> %.1fx faster\n", m["BM_Thinning" + arg],
                  m["BM_OpenCvThinning" + arg], m["BM_OpenCvThinning" + arg] / m["BM_Thinning" + arg]);
    if (m.count("BM_RenderCoverage" + arg) && m.count("BM_RenderSupersampled" + arg))
      std::printf("  drawing it antialiased: celkit %.2f ms, 4 x 4 supersampling %.2f ms -> %.1fx faster\n",
                  m["BM_RenderCoverage" + arg], m["BM_RenderSupersampled" + arg],
                  m["BM_RenderSupersampled" + arg] / m["BM_RenderCoverage" + arg]);
  }
  benchmark::Shutdown();
  return 0;
}
