// Segmentation speed (issue: "Apply >= 500x faster than direct libsvm ... <= 5 ms per 720x480
// frame; training with grid search <= 10 s for about 200 samples").
//  - apply: the decision table against libsvm's svm_predict per pixel (the paper's method) on the
//    same 720x480 frame, with the agreement of their labels;
//  - table build, once per model, against every 8-bit colour's decision in libsvm's arithmetic;
//  - training with grid search, ~200 and 2000 samples;
//  (the library build's speed is bench_library's);
//  - the default method (exposure matching) against the paper's on a frame of the kid over wood,
//    per frame, with the IoU of each over the wood sequence (every 3rd frame);
//  - the line-art method against the paper's on the four photographed drawings, per
//    drawing, with the IoU of each.
// Medians of repeated runs; the machine is shared, so ratios matter more than absolutes.
#include <celkit/core/frame_sequence.h>
#include <celkit/core/image_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/segment/decision_table.h>
#include <celkit/segment/features.h>
#include <celkit/segment/morphology.h>
#include <celkit/segment/segmenter.h>
#include <celkit/segment/train_model.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>
#include "median_reporter.h"
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

namespace {
namespace fs = std::filesystem;
using namespace celkit;

const fs::path kKid = fs::path(CELKIT_DATA_DIR) / "kid" / "scanned";
const fs::path kWood = fs::path(CELKIT_DATA_DIR) / "kid" / "scanned_wood";
const fs::path kDrawings = fs::path(CELKIT_DATA_DIR) / "drawings";
constexpr const char* kDrawingNames[] = {"char1", "char2", "char3", "char4"};

std::vector<segment::TrainingFrame> training_of(const fs::path& set) {
  std::vector<segment::TrainingFrame> t;
  for (const char* n : {"0000", "0030", "0060"})
    t.push_back({set / "frames" / ("frame_" + std::string(n) + ".jpg"), set / "scribbles" / ("frame_" + std::string(n) + ".png")});
  return t;
}

std::vector<segment::TrainingFrame> kid_training() { return training_of(kKid); }

const segment::SegmentationModel& wood_model() {
  static const segment::SegmentationModel model = segment::train_model(training_of(kWood));
  return model;
}

constexpr segment::Method kMethods[] = {segment::Method::Paper, segment::Method::Exposure};

const segment::SegmentationModel& kid_model() {
  static const segment::SegmentationModel model = segment::train_model(kid_training());
  return model;
}

// A soft-margin model (C fixed at 2^-3, gamma by CV) on the paper's ~200 samples: most samples
// become support vectors, as in models with overlapping colours. libsvm's cost grows with the
// support-vector count; the table's does not.
const segment::SegmentationModel& soft_model() {
  static const segment::SegmentationModel model = [] {
    segment::TrainOptions options;
    options.grid.max_samples_per_class = 100;
    options.grid.log2_c_min = options.grid.log2_c_max = -3;
    return segment::train_model(kid_training(), options);
  }();
  return model;
}

const segment::SegmentationModel& model_for(int which) { return which == 0 ? kid_model() : soft_model(); }

const cv::Mat& frame_720x480() {
  static const cv::Mat frame = [] {
    cv::Mat f;
    cv::resize(segment::to_rgb(read_image(kKid / "frames" / "frame_0045.jpg")), f, cv::Size(720, 480), 0, 0, cv::INTER_AREA);
    return f;
  }();
  return frame;
}

// One 720x480 frame of the kid over wood, with the wood model, by the paper's method (0) or
// with exposure matching (1), morphology included.
void BM_ApplyWood(benchmark::State& state) {
  static const cv::Mat frame = [] {
    cv::Mat f;
    cv::resize(read_image(kWood / "frames" / "frame_0045.jpg"), f, cv::Size(720, 480), 0, 0, cv::INTER_AREA);
    return f;
  }();
  const segment::Segmenter segmenter(wood_model(), segment::Classification::Tabulated, kMethods[state.range(0)]);
  for (auto _ : state) benchmark::DoNotOptimize(segmenter.segment(frame, {}, {}));
}

// Mean and minimum IoU of a method over every 3rd frame of the wood sequence.
std::pair<double, double> wood_iou(segment::Method method) {
  const segment::Segmenter segmenter(wood_model(), segment::Classification::Tabulated, method);
  double sum = 0, lowest = 1;
  int count = 0;
  const auto frames = list_frames(kWood / "frames");
  for (std::size_t i = 0; i < frames.size(); i += 3, ++count) {
    const cv::Mat mask = segmenter.segment(read_image(frames[i]), {}, {});
    const double v = iou(mask, mask_from_image(read_image(kWood / "truth" / (frames[i].stem().string() + ".png"))));
    sum += v, lowest = std::min(lowest, v);
  }
  return {sum / count, lowest};
}

// A drawing with its model, trained once from its labels.json.
struct Drawing {
  cv::Mat image, truth;
  segment::SegmentationModel model;
};

const std::vector<Drawing>& drawings() {
  static const std::vector<Drawing> all = [] {
    std::vector<Drawing> d;
    for (const char* name : kDrawingNames) {
      const fs::path dir = kDrawings / name;
      d.push_back({read_image(dir / "image.png"), mask_from_image(read_image(dir / "mask.png")),
                   segment::train_model({{{}, dir / "labels.json"}})});
    }
    return d;
  }();
  return all;
}

constexpr segment::Method kDrawingMethods[] = {segment::Method::Paper, segment::Method::LineArt};

// All four drawings, each by the paper's method (0) or the line-art method (1), every step
// after decoding included; one iteration segments the four.
void BM_ApplyDrawings(benchmark::State& state) {
  std::vector<std::unique_ptr<segment::Segmenter>> segmenters;
  for (const Drawing& d : drawings())
    segmenters.push_back(std::make_unique<segment::Segmenter>(d.model, segment::Classification::Tabulated,
                                                               kDrawingMethods[state.range(0)]));
  for (auto _ : state)
    for (std::size_t i = 0; i < segmenters.size(); ++i)
      benchmark::DoNotOptimize(segmenters[i]->segment(drawings()[i].image, {}, {}));
}

double drawing_iou(std::size_t i, segment::Method method) {
  const Drawing& d = drawings()[i];
  const segment::Segmenter segmenter(d.model, segment::Classification::Tabulated, method);
  return iou(segmenter.segment(d.image, {}, {}), d.truth);
}

void BM_ApplyTable(benchmark::State& state) {
  const segment::Segmenter segmenter(model_for(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(segmenter.classify(frame_720x480()));
}

void BM_ApplyLibsvm(benchmark::State& state) {
  const segment::Segmenter segmenter(model_for(static_cast<int>(state.range(0))), segment::Classification::Libsvm);
  for (auto _ : state) benchmark::DoNotOptimize(segmenter.classify(frame_720x480()));
}

const segment::SegmentationModel& table_model(int which) { return which == 2 ? wood_model() : model_for(which); }

// The table of the kid's grid-searched model (0), the soft-margin model (1) and the wood model
// (2: large coefficients, whose interval bounds decide few octree boxes).
void BM_TableBuild(benchmark::State& state) {
  const segment::SvmClassifier classifier(table_model(static_cast<int>(state.range(0))).svm.libsvm_model, 3);
  for (auto _ : state) benchmark::DoNotOptimize(segment::DecisionTable(classifier));
}

// The peer: every 8-bit colour's decision in libsvm's arithmetic, on the same threads, which is
// what the table costs where no octree box is decided and the kernel is not factored.
void BM_EveryColourExact(benchmark::State& state) {
  const segment::SvmClassifier classifier(table_model(static_cast<int>(state.range(0))).svm.libsvm_model, 3);
  for (auto _ : state) {
    std::atomic<long> character{0};
    tbb::parallel_for(0, 256, [&](int r) {
      long count = 0;
      for (int g = 0; g < 256; ++g)
        for (int b = 0; b < 256; ++b) {
          const double x[3] = {r / 255.0, g / 255.0, b / 255.0};
          count += classifier.is_character(x);
        }
      character += count;
    });
    benchmark::DoNotOptimize(character.load());
  }
}

void BM_TrainGridSearch(benchmark::State& state) {
  segment::TrainOptions options;
  options.grid.max_samples_per_class = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(segment::train_model(kid_training(), options));
}

BENCHMARK(BM_ApplyWood)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_ApplyDrawings)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_ApplyTable)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_ApplyLibsvm)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(3)->Iterations(2)->ReportAggregatesOnly(true);
BENCHMARK(BM_TableBuild)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_EveryColourExact)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Repetitions(3)->Iterations(1)->ReportAggregatesOnly(true);
BENCHMARK(BM_TrainGridSearch)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Repetitions(3)->Iterations(1)->ReportAggregatesOnly(true);

double label_agreement(const segment::SegmentationModel& model) {
  const segment::Segmenter table(model), libsvm(model, segment::Classification::Libsvm);
  const cv::Mat a = table.classify(frame_720x480()), b = libsvm.classify(frame_720x480());
  return 1.0 - static_cast<double>(cv::countNonZero(a != b)) / a.total();
}

}  // namespace

int main(int argc, char** argv) {
  auto m = run_benchmarks_for_medians(argc, argv);
  for (int which : {0, 1}) {
    const std::string arg = "/" + std::to_string(which);
    const segment::SegmentationModel& model = model_for(which);
    if (m.count("BM_ApplyTable" + arg) && m.count("BM_ApplyLibsvm" + arg))
      std::printf("apply 720x480, %s model (%d SVs, C = %g, gamma = %g): table %.3f ms, libsvm %.1f ms per frame -> "
                  "%.0fx; labels agree on %.4f %% of pixels\n",
                  which == 0 ? "grid-searched" : "soft-margin", model.svm.support_vectors, model.svm.c, model.svm.gamma,
                  m["BM_ApplyTable" + arg], m["BM_ApplyLibsvm" + arg], m["BM_ApplyLibsvm" + arg] / m["BM_ApplyTable" + arg],
                  100 * label_agreement(model));
  }
  if (m.count("BM_ApplyWood/0") && m.count("BM_ApplyWood/1")) {
    const auto [paper_mean, paper_min] = wood_iou(segment::Method::Paper);
    const auto [exposure_mean, exposure_min] = wood_iou(segment::Method::Exposure);
    std::printf("kid over wood, 720x480 with morphology: paper %.2f ms, exposure-matched %.2f ms per frame -> %.2fx; "
                "IoU over every 3rd frame: paper mean %.4f min %.4f, exposure-matched mean %.4f min %.4f\n",
                m["BM_ApplyWood/0"], m["BM_ApplyWood/1"], m["BM_ApplyWood/1"] / m["BM_ApplyWood/0"], paper_mean, paper_min,
                exposure_mean, exposure_min);
  }
  if (m.count("BM_ApplyDrawings/0") && m.count("BM_ApplyDrawings/1")) {
    std::printf("drawings (4, 216x475 to 564x547): paper %.2f ms, line-art %.2f ms for the four -> %.2fx; IoU "
                "paper / line-art:",
                m["BM_ApplyDrawings/0"], m["BM_ApplyDrawings/1"], m["BM_ApplyDrawings/1"] / m["BM_ApplyDrawings/0"]);
    for (std::size_t i = 0; i < drawings().size(); ++i)
      std::printf(" %s %.4f / %.4f", kDrawingNames[i], drawing_iou(i, segment::Method::Paper),
                  drawing_iou(i, segment::Method::LineArt));
    std::printf("\n");
  }
  for (int which : {0, 1, 2}) {
    const std::string arg = "/" + std::to_string(which);
    if (!m.count("BM_TableBuild" + arg) || !m.count("BM_EveryColourExact" + arg)) continue;
    const segment::SegmentationModel& model = table_model(which);
    const segment::DecisionTable table(segment::SvmClassifier(model.svm.libsvm_model, 3));
    std::printf("table build, %s model (%d SVs): %.1f ms, every colour in libsvm's arithmetic %.0f ms -> %.0fx; "
                "%d of %d cells on the boundary, %zu colours evaluated in libsvm's arithmetic\n",
                which == 0 ? "kid grid-searched" : which == 1 ? "kid soft-margin" : "wood", model.svm.support_vectors,
                m["BM_TableBuild" + arg], m["BM_EveryColourExact" + arg],
                m["BM_EveryColourExact" + arg] / m["BM_TableBuild" + arg], table.stats().boundary_cells,
                table.stats().boundary_cells + table.stats().decided_cells, table.stats().exact_colours);
  }
  if (m.count("BM_TrainGridSearch/100"))
    std::printf("training with grid search: %.0f ms for 200 samples, %.0f ms for 2000 samples\n",
                m["BM_TrainGridSearch/100"], m["BM_TrainGridSearch/1000"]);
  benchmark::Shutdown();
  return 0;
}
