// Contour inbetweening speed and fidelity (issue 3: "per layer at 576x1008: fit, meshing and
// slicing timed separately, and a dense direct RBF solve using every contour point as the
// fidelity and speed reference in the same run. Target <= 100 ms per layer, within 0.5 px mean
// Chamfer distance of the dense reference").
// Layers of the kid keys 0 and 60: 1 head, 2 near arm, 3 body. The dense solve is O(n^3) in the
// contour samples; the body (about 10,600 samples) would take minutes, so the dense reference
// runs on the head and the arm.
#include <celkit/contour/layer_inbetween.h>
#include <celkit/contour/layer_partition.h>
#include <celkit/core/chamfer.h>

#include <cstdio>
#include <filesystem>

#include <benchmark/benchmark.h>

#include "median_reporter.h"

namespace {
namespace fs = std::filesystem;
using namespace celkit;
using namespace celkit::contour;

const fs::path kLayers = fs::path(CELKIT_DATA_DIR) / "kid" / "layers";

const cv::Mat& key_layer(int frame, int id) {
  static std::map<std::pair<int, int>, cv::Mat> cache;
  auto& mask = cache[{frame, id}];
  if (mask.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", frame);
    mask = layer_mask(read_layer_partition(kLayers / name, kLayers / "layers.json"), id);
  }
  return mask;
}

ContourOptions options_for(bool dense) {
  ContourOptions options;
  if (dense) options.rbf.tile_size = 0;
  return options;
}

void BM_Fit(benchmark::State& state) {
  const int id = static_cast<int>(state.range(0));
  const bool dense = state.range(1) != 0;
  std::size_t samples = 0;
  for (auto _ : state) {
    const LayerSurface layer = fit_layer_surface(key_layer(0, id), key_layer(60, id), options_for(dense));
    samples = layer.samples.size();
  }
  state.counters["samples"] = static_cast<double>(samples);
}

void BM_Mesh(benchmark::State& state) {
  const int id = static_cast<int>(state.range(0));
  const bool dense = state.range(1) != 0;
  const LayerSurface layer = fit_layer_surface(key_layer(0, id), key_layer(60, id), options_for(dense));
  std::size_t triangles = 0;
  for (auto _ : state) triangles = mesh_layer_surface(layer, SlabSampling{}).slab.mesh.triangles.size();
  state.counters["triangles"] = static_cast<double>(triangles);
}

void BM_Slice(benchmark::State& state) {
  const int id = static_cast<int>(state.range(0));
  const LayerSurface layer = fit_layer_surface(key_layer(0, id), key_layer(60, id));
  const LayerMesh mesh = mesh_layer_surface(layer, SlabSampling{});
  for (auto _ : state) benchmark::DoNotOptimize(place_slice(layer, mesh, 0.5, key_layer(0, id).size()));
}

BENCHMARK(BM_Fit)->ArgsProduct({{1, 2, 3}, {0}})->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Mesh)->ArgsProduct({{1, 2, 3}, {0}})->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Slice)->DenseRange(1, 3)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Fit)->ArgsProduct({{1, 2}, {1}})->Unit(benchmark::kMillisecond)->Repetitions(3)->Iterations(1)->ReportAggregatesOnly(true);
BENCHMARK(BM_Mesh)->ArgsProduct({{1, 2}, {1}})->Unit(benchmark::kMillisecond)->Repetitions(3)->Iterations(1)->ReportAggregatesOnly(true);

// Mean Chamfer distance (px) between the tiled and the dense slices at t.
double chamfer_to_dense(int id, double t) {
  const cv::Size size = key_layer(0, id).size();
  const LayerInbetween tiled(key_layer(0, id), key_layer(60, id), options_for(false));
  const LayerInbetween dense(key_layer(0, id), key_layer(60, id), options_for(true));
  return chamfer_distance(sample_closed_polylines(tiled.at(t).polygons), sample_closed_polylines(dense.at(t).polygons))
      .mean();
}

}  // namespace

int main(int argc, char** argv) {
  auto m = run_benchmarks_for_medians(argc, argv);
  const char* names[] = {"", "head", "near arm", "body"};
  for (int id : {1, 2, 3}) {
    const std::string tiled = "/" + std::to_string(id) + "/0", dense = "/" + std::to_string(id) + "/1";
    if (!m.count("BM_Fit" + tiled) || !m.count("BM_Mesh" + tiled) || !m.count("BM_Slice/" + std::to_string(id))) continue;
    const double fit = m["BM_Fit" + tiled], mesh = m["BM_Mesh" + tiled], slice = m["BM_Slice/" + std::to_string(id)];
    std::printf("layer %d (%s): fit %.1f ms + mesh %.1f ms + slice %.1f ms = %.1f ms per layer", id, names[id], fit, mesh,
                slice, fit + mesh + slice);
    if (m.count("BM_Fit" + dense) && m.count("BM_Mesh" + dense)) {
      const double reference = m["BM_Fit" + dense] + m["BM_Mesh" + dense] + slice;
      std::printf("; dense direct solve %.0f ms -> %.0fx; Chamfer to dense at t = 0.25/0.5/0.75: %.3f/%.3f/%.3f px",
                  reference, reference / (fit + mesh + slice), chamfer_to_dense(id, 0.25), chamfer_to_dense(id, 0.5),
                  chamfer_to_dense(id, 0.75));
    }
    std::printf("\n");
  }
  benchmark::Shutdown();
  return 0;
}
