// celkit demo [-o OUTDIR] [--data DIR]: the main job on the demo data, end to end.
#include <cmath>
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>
#include <celkit/core/json_io.h>
#include <celkit/pipeline/build_library.h>
#include <celkit/pipeline/contour_job.h>
#include <celkit/pipeline/inbetween_job.h>
#include <celkit/pipeline/tween_job.h>
#include <celkit/pipeline/vectorize_job.h>
#include <celkit/pipeline/evaluate_segmentation.h>
#include <celkit/segment/train_model.h>

#include "commands.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace fs = std::filesystem;
namespace {

struct DemoArguments {
  std::string output = "celkit-demo";
  std::string data;
  int jobs = 0;
};

// Character library of the kid sequence: train on the scribbles of frames 0, 30, 60; segment
// all 61 frames; score against the true masks.
nlohmann::json character_library_demo(const fs::path& data, const fs::path& out, int jobs) {
  const fs::path kid = data / "kid" / "scanned";
  if (!fs::is_directory(kid)) throw InputError(kid.string() + ": demo data not found (pass --data DIR)");
  std::vector<segment::TrainingFrame> training;
  for (const char* n : {"0000", "0030", "0060"})
    training.push_back({kid / "frames" / ("frame_" + std::string(n) + ".jpg"),
                        kid / "scribbles" / ("frame_" + std::string(n) + ".png")});
  std::printf("[1/7] training the SVM colour model on scribbles of frames 0, 30, 60\n");
  const segment::SegmentationModel model = segment::train_model(training);
  segment::save_model(out / "kid_model.json", model);
  std::printf("      C = 2^%g, gamma = 2^%g, CV accuracy %.4f, %d support vectors\n", std::log2(model.svm.c),
              std::log2(model.svm.gamma), model.svm.cv_accuracy, model.svm.support_vectors);

  std::printf("[2/7] building the character library of %s\n", (kid / "frames").c_str());
  pipeline::LibraryBuildOptions options;
  options.model = out / "kid_model.json";
  options.output = out / "kid_library";
  options.frames = list_frames(kid / "frames");
  options.jobs = jobs;
  options.force = true;
  options.progress = terminal_progress("      library");
  const pipeline::LibraryBuildSummary s = pipeline::build_library(options);
  std::printf("      %zu frames in %.2f s (%.1f frames/s), %zu flagged for a look\n", s.frames, s.seconds,
              s.frames / s.seconds, s.flagged);

  std::printf("[3/7] scoring the masks against the true masks\n");
  const pipeline::SegmentationScores scores = pipeline::evaluate_segmentation(options.output, kid / "truth", 0.95);
  write_json(out / "kid_eval.json", pipeline::to_json(scores));
  std::printf("      mean IoU %.4f, min IoU %.4f (%s)\n", scores.mean_iou, scores.min_iou, scores.min_frame.c_str());
  return {{{"path", "kid_model.json"}, {"kind", "model"}},
          {{"path", "kid_library/manifest.json"}, {"kind", "library"}},
          {{"path", "kid_library/contact_sheet.png"}, {"kind", "preview"}},
          {{"path", "kid_eval.json"}, {"kind", "evaluation"}}};
}

// The kid's keys 0 and 60 with their layer partitions (the partitions a user paints), at t =
// 0.25, 0.5, 0.75: the inputs of the contour and the raster inbetween stages.
template <class JobOptions>
void kid_keys(const fs::path& kid, JobOptions& options) {
  options.key_a = kid / "rgba" / "frame_0000.png";
  options.key_b = kid / "rgba" / "frame_0060.png";
  options.layers_a = kid / "layers" / "frame_0000.png";
  options.layers_b = kid / "layers" / "frame_0060.png";
  options.layer_names = kid / "layers" / "layers.json";
  options.timing = "0.25,0.5,0.75";
}

// Contour inbetweens of the kid's layers between keys 0 and 60 (the partitions a user paints).
nlohmann::json contour_demo(const fs::path& data, const fs::path& out) {
  const fs::path kid = data / "kid";
  std::printf("[4/7] contour inbetweens of the kid's layers between keys 0 and 60, t = 0.25, 0.5, 0.75\n");
  pipeline::ContourJobOptions options;
  kid_keys(kid, options);
  options.output = out / "kid_contour";
  const pipeline::ContourJobSummary s = pipeline::run_contour_job(options);
  std::printf("      %zu layers fitted in %.2f s, %zu inbetweens sliced in %.2f s\n", s.layers, s.fit_seconds, s.ts.size(),
              s.slice_seconds);
  return {{{"path", "kid_contour/manifest.json"}, {"kind", "contour inbetweens"}},
          {{"path", "kid_contour/overlay.png"}, {"kind", "preview"}}};
}

// Raster inbetweens of the kid between keys 0 and 60: contours and elastic-registration textures.
nlohmann::json inbetween_demo(const fs::path& data, const fs::path& out) {
  const fs::path kid = data / "kid";
  std::printf("[5/7] raster inbetweens of the kid between keys 0 and 60 (contours + elastic registration), t = 0.25, "
              "0.5, 0.75\n");
  pipeline::InbetweenJobOptions options;
  kid_keys(kid, options);
  options.output = out / "kid_inbetween";
  const pipeline::InbetweenJobSummary s = pipeline::run_inbetween_job(options);
  std::printf("      %zu layers fitted and registered in %.2f s, %zu inbetweens in %.2f s\n", s.layers, s.fit_seconds,
              s.ts.size(), s.render_seconds);
  return {{{"path", "kid_inbetween/manifest.json"}, {"kind", "raster inbetweens"}},
          {{"path", "kid_inbetween/preview.png"}, {"kind", "preview"}}};
}

// The kid's key 0 line art as a stroke graph.
nlohmann::json vectorize_demo(const fs::path& data, const fs::path& out) {
  std::printf("[6/7] vectorizing the kid's key 0 line art into a stroke graph\n");
  pipeline::VectorizeJobOptions options;
  options.scans = {data / "kid" / "lineart" / "frame_0000.png"};
  options.output = out / "kid_vector";
  const auto done = pipeline::run_vectorize_job(options);
  std::printf("      %zu strokes, %zu junctions, %zu ends in %.2f s\n", done[0].strokes, done[0].junctions, done[0].ends,
              done[0].seconds);
  return {{{"path", "kid_vector/manifest.json"}, {"kind", "stroke graphs"}},
          {{"path", "kid_vector/frame_0000_overlay.png"}, {"kind", "preview"}}};
}

// Vector inbetweens of the kid's line art between keys 0 and 60 (scans, vectorized on the way).
nlohmann::json tween_demo(const fs::path& data, const fs::path& out) {
  std::printf("[7/7] vector inbetweens of the kid's line art between keys 0 and 60 along spirals, t = 0.25, 0.5, "
              "0.75\n");
  pipeline::TweenJobOptions options;
  options.key_a = data / "kid" / "lineart" / "frame_0000.png";
  options.key_b = data / "kid" / "lineart" / "frame_0060.png";
  options.timing = "0.25,0.5,0.75";
  options.output = out / "kid_tween";
  const pipeline::TweenJobSummary s = pipeline::run_tween_job(options);
  std::printf("      %zu of %zu strokes matched in %.2f s, %zu inbetweens in %.3f s\n", s.matched, s.strokes_a,
              s.match_seconds, s.ts.size(), s.tween_seconds);
  return {{{"path", "kid_tween/manifest.json"}, {"kind", "vector inbetweens"}},
          {{"path", "kid_tween/onion.png"}, {"kind", "preview"}}};
}

void run_demo(const DemoArguments& a) {
  const fs::path out = a.output;
  nlohmann::json outputs = character_library_demo(a.data, out, a.jobs);
  for (auto& o : contour_demo(a.data, out)) outputs.push_back(std::move(o));
  for (auto& o : inbetween_demo(a.data, out)) outputs.push_back(std::move(o));
  for (auto& o : vectorize_demo(a.data, out)) outputs.push_back(std::move(o));
  for (auto& o : tween_demo(a.data, out)) outputs.push_back(std::move(o));
  write_json(out / "manifest.json", {{"format", "celkit-demo"}, {"outputs", outputs}});
  std::printf("done. Look at %s (frame | mask overlay | cutout), %s (keys, inbetween contours, onion skin), %s\n"
              "(keys, RGBA inbetweens, onion skin), %s (strokes on the line art: junctions red, ends blue,\n"
              "corners green) and %s (vector inbetweens over the keys, trajectories in green); everything is\n"
              "listed in %s\n",
              (out / "kid_library" / "contact_sheet.png").c_str(), (out / "kid_contour" / "overlay.png").c_str(),
              (out / "kid_inbetween" / "preview.png").c_str(),
              (out / "kid_vector" / "frame_0000_overlay.png").c_str(), (out / "kid_tween" / "onion.png").c_str(),
              (out / "manifest.json").c_str());
}

}  // namespace

void add_demo_command(CLI::App& app, const std::string& default_data_dir) {
  CLI::App* demo = app.add_subcommand("demo", "Run celkit's jobs on the demo data in data/ and write what to look at");
  auto args = std::make_shared<DemoArguments>();
  args->data = default_data_dir;
  demo->add_option("-o,--output", args->output, "Output folder")->capture_default_str();
  demo->add_option("--data", args->data, "The demo data folder (the repository's data/)")->capture_default_str();
  demo->add_option("-j,--jobs", args->jobs, "Frames in parallel (0 = all cores)")->check(CLI::NonNegativeNumber);
  demo->callback([args] { run_demo(*args); });
}

}  // namespace celkit::cli
