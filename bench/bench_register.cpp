// Elastic registration speed (issue 4: "registration per pair at 576x1008 (kid) and 720x537
// (popeye), with DIS (medium preset) in the same run as the reference; targets <= 150 ms per
// pair, the whole `celkit inbetween` for 3 layers and one t <= 1 s").
// A pair is one direction: key A registered onto key B (whole frames, luminance over white).
#include <celkit/core/image_io.h>
#include <celkit/pipeline/raster_inbetween.h>
#include <celkit/register/elastic_registration.h>

#include <cstdio>
#include <filesystem>

#include <benchmark/benchmark.h>
#include <opencv2/video/tracking.hpp>

#include "median_reporter.h"

namespace {
namespace fs = std::filesystem;
using namespace celkit;

const fs::path kData = CELKIT_DATA_DIR;

struct Pair {
  cv::Mat a, b;
};

const Pair& pair(int which) {
  static const Pair kid{registration::registration_luminance(read_image(kData / "kid/rgba/frame_0000.png")),
                        registration::registration_luminance(read_image(kData / "kid/rgba/frame_0060.png"))};
  static const Pair popeye{registration::registration_luminance(read_image(kData / "popeye/frames/T03-4_f_00312.png")),
                           registration::registration_luminance(read_image(kData / "popeye/frames/T03-4_f_00313.png"))};
  return which == 0 ? kid : popeye;
}

void BM_Elastic(benchmark::State& state) {
  const Pair& p = pair(static_cast<int>(state.range(0)));
  int steps = 0;
  double reduction = 0;
  for (auto _ : state) {
    const auto r = registration::register_elastic(p.a, p.b);
    steps = r.iterations;
    reduction = r.distance_after / r.distance_before;
  }
  state.counters["steps"] = steps;
  state.counters["ssd_left"] = reduction;  // the distance left, as a fraction of no transform
}

void BM_Dis(benchmark::State& state) {
  const Pair& p = pair(static_cast<int>(state.range(0)));
  cv::Mat a8, b8, flow;
  p.a.convertTo(a8, CV_8U, 255), p.b.convertTo(b8, CV_8U, 255);
  for (auto _ : state) {
    cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM)->calc(a8, b8, flow);
    benchmark::DoNotOptimize(flow.data);
  }
}

// The whole raster inbetween of the kid: 3 layers fitted and registered both ways, one t.
void BM_Inbetween(benchmark::State& state) {
  const cv::Mat a = read_image(kData / "kid/rgba/frame_0000.png"), b = read_image(kData / "kid/rgba/frame_0060.png");
  const auto la = contour::read_layer_partition(kData / "kid/layers/frame_0000.png", kData / "kid/layers/layers.json");
  const auto lb = contour::read_layer_partition(kData / "kid/layers/frame_0060.png", kData / "kid/layers/layers.json");
  for (auto _ : state) {
    const pipeline::RasterInbetween inbetween(a, b, la, lb);
    benchmark::DoNotOptimize(inbetween.at(0.5).rgba.data);
  }
}

BENCHMARK(BM_Elastic)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(5)->Iterations(1)->ReportAggregatesOnly(true);
BENCHMARK(BM_Dis)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(5)->Iterations(1)->ReportAggregatesOnly(true);
BENCHMARK(BM_Inbetween)->Unit(benchmark::kMillisecond)->Repetitions(3)->Iterations(1)->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  auto m = run_benchmarks_for_medians(argc, argv);
  const char* names[] = {"kid 576x1008", "popeye 720x537"};
  for (int i = 0; i < 2; ++i) {
    const std::string arg = "/" + std::to_string(i);
    if (m.count("BM_Elastic" + arg) && m.count("BM_Dis" + arg)) {
      std::printf("%-15s elastic registration %.1f ms, DIS medium %.1f ms: %.2fx DIS (target <= 150 ms)\n", names[i],
                  m["BM_Elastic" + arg], m["BM_Dis" + arg], m["BM_Elastic" + arg] / m["BM_Dis" + arg]);
    }
  }
  if (m.count("BM_Inbetween")) std::printf("whole kid inbetween, 3 layers, one t: %.0f ms (target <= 1000 ms)\n", m["BM_Inbetween"]);
  return 0;
}
