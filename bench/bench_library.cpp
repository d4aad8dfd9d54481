// Library build at archive scale (issue: "1,000 frames at 576x1008 end to end <= 40 s on 2
// cores"; README, "Archive scale"). In one run, on the 61 kid frames (576x1008 JPEGs):
//  - PNG encoding of a cutout and a mask: celkit's write_image (zlib run-length over the up
//    filter) against libpng's default (every filter tried per row, deflate level 6), which it
//    replaces;
//  - the whole build on 2 jobs (decode, exposure-matched SVM, morphology, two PNGs a frame,
//    manifest, contact sheet) against its I/O floor: the same frames decoded and their mask and
//    cutout written, nothing segmented;
//  - the same build as 2 shards of 1 job each, side by side, then merged, against one build.
// Medians of repeated runs; the machine is shared, so ratios matter more than absolutes.
#include <cstdio>
#include <filesystem>
#include <thread>
#include <unistd.h>

#include <benchmark/benchmark.h>
#include <OpenImageIO/imageio.h>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <celkit/core/frame_sequence.h>
#include <celkit/core/image_io.h>
#include <celkit/pipeline/build_library.h>
#include <celkit/pipeline/library_shards.h>
#include <celkit/segment/segmenter.h>
#include <celkit/segment/train_model.h>

#include "median_reporter.h"

namespace {
namespace fs = std::filesystem;
using namespace celkit;

const fs::path kKid = fs::path(CELKIT_DATA_DIR) / "kid" / "scanned";
const fs::path kScratch = fs::temp_directory_path() / ("celkit-bench-library-" + std::to_string(::getpid()));

const fs::path& model_file() {
  static const fs::path path = [] {
    std::vector<segment::TrainingFrame> training;
    for (const char* n : {"0000", "0030", "0060"})
      training.push_back({kKid / "frames" / ("frame_" + std::string(n) + ".jpg"),
                          kKid / "scribbles" / ("frame_" + std::string(n) + ".png")});
    fs::create_directories(kScratch);
    segment::save_model(kScratch / "model.json", segment::train_model(training));
    return kScratch / "model.json";
  }();
  return path;
}

// A kid frame's cutout and mask, as the build writes them.
const std::pair<cv::Mat, cv::Mat>& cutout_and_mask() {
  static const std::pair<cv::Mat, cv::Mat> images = [] {
    const cv::Mat rgb = segment::to_rgb(read_image(kKid / "frames" / "frame_0030.jpg"));
    const cv::Mat mask = read_image(kKid / "truth" / "frame_0030.png");
    cv::Mat gray = mask.channels() == 1 ? mask : cv::Mat();
    if (gray.empty()) cv::cvtColor(mask, gray, cv::COLOR_RGB2GRAY);
    cv::Mat rgba;
    cv::Mat planes[] = {rgb, gray};
    cv::merge(planes, 2, rgba);
    rgba.setTo(cv::Scalar::all(0), gray == 0);  // straight alpha, nothing under alpha 0, as the build writes
    return std::pair{rgba, gray};
  }();
  return images;
}

// libpng's defaults through OpenImageIO, with no celkit setting.
void write_png_default(const fs::path& path, const cv::Mat& image) {
  auto out = OIIO::ImageOutput::create(path.string());
  const OIIO::ImageSpec spec(image.cols, image.rows, image.channels(), OIIO::TypeDesc::UINT8);
  if (!out || !out->open(path.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.data) || !out->close())
    throw std::runtime_error("cannot write " + path.string());
}

void BM_PngWrite(benchmark::State& state) {
  const auto& [cutout, mask] = cutout_and_mask();
  const fs::path a = kScratch / "cutout.png", b = kScratch / "mask.png";
  fs::create_directories(kScratch);
  for (auto _ : state) {
    if (state.range(0) == 0) {
      write_png_default(a, cutout);
      write_png_default(b, mask);
    } else {
      write_image(a, cutout);
      write_image(b, mask);
    }
  }
  state.counters["bytes"] = static_cast<double>(fs::file_size(a) + fs::file_size(b));
}

pipeline::LibraryBuildOptions build_options(const fs::path& out, int jobs) {
  pipeline::LibraryBuildOptions o;
  o.model = model_file();
  o.output = out;
  o.frames = list_frames(kKid / "frames");
  o.jobs = jobs;
  o.force = true;
  return o;
}

void BM_LibraryBuild(benchmark::State& state) {
  const pipeline::LibraryBuildOptions o = build_options(kScratch / "single", 2);
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::build_library(o));
}

void BM_IoFloor(benchmark::State& state) {
  const std::vector<fs::path> frames = list_frames(kKid / "frames");
  const cv::Mat& mask = cutout_and_mask().second;
  tbb::task_arena arena(2);
  for (auto _ : state)
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, frames.size(), [&](std::size_t i) {
        const cv::Mat rgb = segment::to_rgb(read_image(frames[i]));
        cv::Mat rgba;
        cv::cvtColor(rgb, rgba, cv::COLOR_RGB2RGBA);
        const std::string stem = frames[i].stem().string();
        write_image(kScratch / "floor" / "masks" / (stem + ".png"), mask);
        write_image(kScratch / "floor" / "cutouts" / (stem + ".png"), rgba);
      });
    });
}

void BM_TwoShardsAndMerge(benchmark::State& state) {
  const fs::path out = kScratch / "sharded";
  for (auto _ : state) {
    std::vector<std::thread> shards;
    for (std::size_t i = 0; i < 2; ++i)
      shards.emplace_back([&, i] {
        pipeline::LibraryBuildOptions o = build_options(out, 1);
        o.shard = pipeline::Shard{i, 2};
        pipeline::build_library(o);
      });
    for (std::thread& t : shards) t.join();
    benchmark::DoNotOptimize(pipeline::merge_library(out));
  }
}

BENCHMARK(BM_PngWrite)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_LibraryBuild)->Unit(benchmark::kMillisecond)->Repetitions(5)->Iterations(1)->ReportAggregatesOnly(true);
BENCHMARK(BM_IoFloor)->Unit(benchmark::kMillisecond)->Repetitions(5)->Iterations(1)->ReportAggregatesOnly(true);
BENCHMARK(BM_TwoShardsAndMerge)->Unit(benchmark::kMillisecond)->Repetitions(5)->Iterations(1)->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  auto m = run_benchmarks_for_medians(argc, argv);
  if (m.count("BM_PngWrite/0") && m.count("BM_PngWrite/1"))
    std::printf("PNG cutout + mask, 576x1008: libpng default %.1f ms, celkit %.1f ms -> %.2fx faster\n", m["BM_PngWrite/0"],
                m["BM_PngWrite/1"], m["BM_PngWrite/0"] / m["BM_PngWrite/1"]);
  if (m.count("BM_LibraryBuild") && m.count("BM_IoFloor"))
    std::printf("library build, 61 frames on 2 jobs: %.0f ms = %.1f frames/s (1,000 frames: %.1f s); its I/O floor %.0f ms "
                "-> the build takes %.2fx the floor\n",
                m["BM_LibraryBuild"], 61000.0 / m["BM_LibraryBuild"], m["BM_LibraryBuild"] / 61.0, m["BM_IoFloor"],
                m["BM_LibraryBuild"] / m["BM_IoFloor"]);
  if (m.count("BM_LibraryBuild") && m.count("BM_TwoShardsAndMerge"))
    std::printf("two shards of 1 job side by side, then the merge: %.0f ms -> %.2fx one build on 2 jobs\n",
                m["BM_TwoShardsAndMerge"], m["BM_TwoShardsAndMerge"] / m["BM_LibraryBuild"]);
  benchmark::Shutdown();
  fs::remove_all(kScratch);
  return 0;
}
