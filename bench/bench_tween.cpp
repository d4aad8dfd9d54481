// Stroke inbetweening speed (issue 6: "matching and one inbetween for the kid (123 strokes);
// targets <= 50 ms matching, <= 5 ms per inbetween (the paper: about 1 s per automated result)").
// Keys: the kid's true centrelines at frames 0 and 60. Matching is compared with the paper's E
// alone (no proximity term) in the same run; the spiral inbetween with linear trajectories.
// Skeletal interpolation (issue 16: "<= 5 ms per frame for ~300 strokes, beside spirals in one
// run"): the kid's scans at frames 0 and 60 vectorized (about 330 strokes), with the skeleton of
// data/kid/skeletons (arm, body, head; key B's fitted), against spirals and linear trajectories
// on the same keys.
// Kort's matcher (issue 15: "a pair of keys of ~100 strokes each: matching <= 200 ms, Coons
// inbetween <= 5 ms per frame, against CTA in the same run"): the kid's true centrelines again,
// Kort's whole matching (chains, graph, rules, configurations, both assignments) against CTA's,
// and one Coons inbetween against one along spirals.
// An inbetween of the scans drawn with their ink (core/key_ink.h), against its strokes drawn as
// the keys look (render_line_art), the same inbetween of the kid's frames 0 and 60 (with the
// registration of the two keys' ink along each stroke).
#include <celkit/core/image_io.h>
#include <celkit/core/key_ink.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/kort/kort_tween.h>
#include <celkit/pipeline/tween_keys.h>
#include <celkit/tween/skeleton.h>
#include <celkit/tween/stroke_tween.h>

#include <cstdio>
#include <filesystem>

#include <benchmark/benchmark.h>

#include "median_reporter.h"

namespace {
namespace fs = std::filesystem;
using namespace celkit;

const StrokeGraph& key(int frame) {
  static const StrokeGraph a = pipeline::stroke_graph_from_svg(fs::path(CELKIT_DATA_DIR) / "kid/vector_gt/frame_0000_centerlines.svg");
  static const StrokeGraph b = pipeline::stroke_graph_from_svg(fs::path(CELKIT_DATA_DIR) / "kid/vector_gt/frame_0060_centerlines.svg");
  return frame == 0 ? a : b;
}

const StrokeGraph& scan(int frame) {
  static const StrokeGraph a = pipeline::read_tween_key(fs::path(CELKIT_DATA_DIR) / "kid/lineart/frame_0000.png");
  static const StrokeGraph b = pipeline::read_tween_key(fs::path(CELKIT_DATA_DIR) / "kid/lineart/frame_0060.png");
  return frame == 0 ? a : b;
}

// Arg: 0 linear, 1 spirals, 2 skeletal.
tween::TweenOptions path_model(int model) {
  tween::TweenOptions o;
  o.linear = model == 0;
  if (model == 2) o.skeletal = tween::SkeletalOptions{tween::read_skeleton(fs::path(CELKIT_DATA_DIR) / "kid/skeletons/frame_0000.json")};
  return o;
}

void BM_ScanInbetween(benchmark::State& state) {
  const tween::StrokeTween tween(scan(0), scan(60), path_model(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(tween.at(0.5).strokes.data());
  state.counters["strokes"] = static_cast<double>(scan(0).strokes.size());
}

// Arg: 1 drawn with the scans' ink, 0 its strokes drawn as the keys look (the method it adds to).
void BM_DrawInbetween(benchmark::State& state) {
  static const cv::Mat ink_a = read_image(fs::path(CELKIT_DATA_DIR) / "kid/lineart/frame_0000.png");
  static const cv::Mat ink_b = read_image(fs::path(CELKIT_DATA_DIR) / "kid/lineart/frame_0060.png");
  const TracedInbetween inbetween = tween::StrokeTween(scan(0), scan(60)).traced(0.5);
  for (auto _ : state) {
    const cv::Mat art = state.range(0) ? draw_with_key_ink(inbetween, ink_a, ink_b, 0.5) : render_line_art(inbetween.graph);
    benchmark::DoNotOptimize(art.data);
  }
}

void BM_ScanMatching(benchmark::State& state) {
  const tween::TweenOptions o = path_model(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(tween::StrokeTween(scan(0), scan(60), o).matching().matches().size());
}

void BM_Matching(benchmark::State& state) {
  tween::MatchingOptions o;
  o.proximity = state.range(0) ? o.proximity : 0.0;
  std::size_t matched = 0;
  for (auto _ : state) matched = tween::StrokeMatching(key(0), key(60), o).matches().size();
  state.counters["matched"] = static_cast<double>(matched);
}

void BM_Inbetween(benchmark::State& state) {
  tween::TweenOptions o;
  o.linear = state.range(0) == 0;
  const tween::StrokeTween tween(key(0), key(60), o);
  for (auto _ : state) benchmark::DoNotOptimize(tween.at(0.5).strokes.data());
}

void BM_KortMatching(benchmark::State& state) {
  std::size_t matched = 0;
  for (auto _ : state) matched = kort::KortMatching(key(0), key(60)).matches().size();
  state.counters["chains matched"] = static_cast<double>(matched);
}

void BM_KortInbetween(benchmark::State& state) {
  kort::KortTweenOptions o;
  o.linear = state.range(0) == 0;
  const kort::KortTween tween(key(0), key(60), o);
  for (auto _ : state) benchmark::DoNotOptimize(tween.at(0.5).strokes.data());
}

BENCHMARK(BM_KortMatching)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_KortInbetween)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Matching)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Inbetween)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ScanInbetween)->Arg(2)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DrawInbetween)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ScanMatching)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  auto m = run_benchmarks_for_medians(argc, argv);
  if (m.count("BM_Matching/1") && m.count("BM_Matching/0")) {
    std::printf("matching, kid 123 strokes: %.2f ms with the proximity term, %.2f ms with the paper's E alone: %.2fx "
                "(target <= 50 ms)\n", m["BM_Matching/1"], m["BM_Matching/0"], m["BM_Matching/1"] / m["BM_Matching/0"]);
  }
  if (m.count("BM_KortMatching") && m.count("BM_Matching/1")) {
    std::printf("kort matching, kid %zu strokes: %.2f ms, CTA %.2f ms: %.2fx (target <= 200 ms)\n", key(0).strokes.size(),
                m["BM_KortMatching"], m["BM_Matching/1"], m["BM_KortMatching"] / m["BM_Matching/1"]);
  }
  if (m.count("BM_KortInbetween/1") && m.count("BM_Inbetween/1")) {
    std::printf("one inbetween: %.3f ms by Coons patches (%.3f ms linear), %.3f ms along spirals: %.2fx (target <= 5 ms)\n",
                m["BM_KortInbetween/1"], m["BM_KortInbetween/0"], m["BM_Inbetween/1"], m["BM_KortInbetween/1"] / m["BM_Inbetween/1"]);
  }
  if (m.count("BM_Inbetween/1") && m.count("BM_Inbetween/0")) {
    std::printf("one inbetween: %.3f ms along spirals, %.3f ms linear: %.2fx (target <= 5 ms)\n", m["BM_Inbetween/1"],
                m["BM_Inbetween/0"], m["BM_Inbetween/1"] / m["BM_Inbetween/0"]);
  }
  if (m.count("BM_ScanInbetween/2") && m.count("BM_ScanInbetween/1") && m.count("BM_ScanInbetween/0")) {
    std::printf("one inbetween of %zu strokes: %.3f ms skeletal, %.3f ms along spirals (%.2fx), %.3f ms linear (target <= 5 ms)\n",
                scan(0).strokes.size(), m["BM_ScanInbetween/2"], m["BM_ScanInbetween/1"],
                m["BM_ScanInbetween/2"] / m["BM_ScanInbetween/1"], m["BM_ScanInbetween/0"]);
  }
  if (m.count("BM_DrawInbetween/1") && m.count("BM_DrawInbetween/0")) {
    std::printf("one inbetween of the scans drawn: %.2f ms with their ink, %.2f ms its strokes as they look: %.2fx\n",
                m["BM_DrawInbetween/1"], m["BM_DrawInbetween/0"], m["BM_DrawInbetween/1"] / m["BM_DrawInbetween/0"]);
  }
  if (m.count("BM_ScanMatching/2") && m.count("BM_ScanMatching/1")) {
    std::printf("matching and set-up: %.1f ms with the skeleton (fitted from up to 3 starts, %d guided rounds each), %.1f ms "
                "without: %.2fx\n",
                m["BM_ScanMatching/2"], tween::kSkeletonMatchingRounds, m["BM_ScanMatching/1"],
                m["BM_ScanMatching/2"] / m["BM_ScanMatching/1"]);
  }
  return 0;
}
