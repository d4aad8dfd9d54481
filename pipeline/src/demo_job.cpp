#include <celkit/pipeline/demo_job.h>

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>
#include <celkit/core/json_io.h>
#include <celkit/pipeline/build_library.h>
#include <celkit/pipeline/contour_job.h>
#include <celkit/pipeline/evaluate_segmentation.h>
#include <celkit/pipeline/calm_job.h>
#include <celkit/pipeline/inbetween_job.h>
#include <celkit/pipeline/resequence_job.h>
#include <celkit/pipeline/train_job.h>
#include <celkit/pipeline/tween_job.h>
#include <celkit/pipeline/vectorize_job.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

constexpr const char* kDemoTiming = "0.25,0.5,0.75";
constexpr std::size_t kDemoCalmFrames = 22;  // representative frames 0, 7, 14, 21

template <class... Args>
void say(const DemoJobOptions& o, const char* format, Args... args) {
  if (!o.say) return;
  char line[512];
  std::snprintf(line, sizeof line, format, args...);
  o.say(line);
}

// Stages 1-3: train on the scribbles of frames 0, 30, 60; segment all 61 frames; score them.
std::vector<DemoOutput> character_library_stage(const DemoJobOptions& o) {
  const fs::path kid = o.data / "kid" / "scanned";
  if (!fs::is_directory(kid)) throw InputError(kid.string() + ": demo data not found (pass --data DIR)");
  TrainJobOptions train;
  train.output = o.output / "kid_model.json";
  for (const char* n : {"0000", "0030", "0060"})
    train.frames.push_back({kid / "frames" / ("frame_" + std::string(n) + ".jpg"),
                        kid / "scribbles" / ("frame_" + std::string(n) + ".png")});
  say(o, "[1/9] training the SVM colour model on scribbles of frames 0, 30, 60");
  const segment::SegmentationModel model = run_train_job(train).model;
  say(o, "      C = 2^%g, gamma = 2^%g, CV accuracy %.4f, %d support vectors", std::log2(model.svm.c),
      std::log2(model.svm.gamma), model.svm.cv_accuracy, model.svm.support_vectors);

  say(o, "[2/9] building the character library of %s", (kid / "frames").c_str());
  LibraryBuildOptions options;
  options.model = train.output;
  options.output = o.output / "kid_library";
  options.frames = list_frames(kid / "frames");
  options.jobs = o.jobs;
  options.force = true;
  options.progress = o.library_progress;
  const LibraryBuildSummary s = build_library(options);
  say(o, "      %zu frames in %.2f s (%.1f frames/s), %zu flagged for a look", s.frames, s.seconds, s.frames / s.seconds,
      s.flagged);

  say(o, "[3/9] scoring the masks against the true masks");
  const SegmentationScores scores = evaluate_segmentation(options.output, kid / "truth", 0.95);
  write_json(o.output / "kid_eval.json", to_json(scores));
  say(o, "      mean IoU %.4f, min IoU %.4f (%s)", scores.mean_iou, scores.min_iou, scores.min_frame.c_str());
  return {{"kid_model.json", "model"},
          {"kid_library/manifest.json", "library"},
          {"kid_library/contact_sheet.png", "preview"},
          {"kid_eval.json", "evaluation"}};
}

// The kid's keys 0 and 60 with their layer partitions (the partitions a user paints).
LayerKeyFiles kid_keys(const fs::path& data) {
  const fs::path kid = data / "kid";
  return {kid / "rgba" / "frame_0000.png", kid / "rgba" / "frame_0060.png", kid / "layers" / "frame_0000.png",
          kid / "layers" / "frame_0060.png", kid / "layers" / "layers.json", {}};
}

// Stage 4: contour inbetweens of the kid's layers between keys 0 and 60.
std::vector<DemoOutput> contour_stage(const DemoJobOptions& o) {
  say(o, "[4/9] contour inbetweens of the kid's layers between keys 0 and 60, t = 0.25, 0.5, 0.75");
  ContourJobOptions options;
  options.keys = kid_keys(o.data);
  options.timing = kDemoTiming;
  options.output = o.output / "kid_contour";
  const ContourJobSummary s = run_contour_job(options);
  say(o, "      %zu layers fitted in %.2f s, %zu inbetweens sliced in %.2f s", s.layers, s.fit_seconds, s.ts.size(),
      s.slice_seconds);
  return {{"kid_contour/manifest.json", "contour inbetweens"}, {"kid_contour/overlay.png", "preview"}};
}

// Stage 5: raster inbetweens of the kid between keys 0 and 60.
std::vector<DemoOutput> inbetween_stage(const DemoJobOptions& o) {
  say(o, "[5/9] raster inbetweens of the kid between keys 0 and 60 (contours + elastic registration), t = 0.25, 0.5, "
         "0.75");
  InbetweenJobOptions options;
  options.keys = kid_keys(o.data);
  options.timing = kDemoTiming;
  options.output = o.output / "kid_inbetween";
  const InbetweenJobSummary s = run_inbetween_job(options);
  say(o, "      %zu layers fitted and registered in %.2f s, %zu inbetweens in %.2f s", s.layers, s.fit_seconds,
      s.ts.size(), s.render_seconds);
  return {{"kid_inbetween/manifest.json", "raster inbetweens"}, {"kid_inbetween/preview.png", "preview"}};
}

// Stage 6: the kid's key 0 line art as a stroke graph.
std::vector<DemoOutput> vectorize_stage(const DemoJobOptions& o) {
  say(o, "[6/9] vectorizing the kid's key 0 line art into a stroke graph");
  VectorizeJobOptions options;
  options.scans = {o.data / "kid" / "lineart" / "frame_0000.png"};
  options.output = o.output / "kid_vector";
  const auto done = run_vectorize_job(options);
  say(o, "      %zu strokes, %zu junctions, %zu ends in %.2f s", done[0].strokes, done[0].junctions, done[0].ends,
      done[0].seconds);
  return {{"kid_vector/manifest.json", "stroke graphs"}, {"kid_vector/frame_0000_overlay.png", "preview"}};
}

// Stage 7: vector inbetweens of the kid's line art between keys 0 and 60 (scans, vectorized on the way).
std::vector<DemoOutput> tween_stage(const DemoJobOptions& o) {
  say(o, "[7/9] vector inbetweens of the kid's line art between keys 0 and 60 along spirals, t = 0.25, 0.5, 0.75");
  TweenJobOptions options;
  options.key_a = o.data / "kid" / "lineart" / "frame_0000.png";
  options.key_b = o.data / "kid" / "lineart" / "frame_0060.png";
  options.timing = kDemoTiming;
  options.output = o.output / "kid_tween";
  const TweenJobSummary s = run_tween_job(options);
  say(o, "      %zu of %zu strokes matched in %.2f s, %zu inbetweens in %.3f s", s.matched, s.strokes_a, s.match_seconds,
      s.ts.size(), s.tween_seconds);
  return {{"kid_tween/manifest.json", "vector inbetweens"}, {"kid_tween/onion.png", "preview"}};
}

// Stage 8: the boil of the kid's sketchy line art calmed (the first 22 frames, 3 intervals).
std::vector<DemoOutput> calm_stage(const DemoJobOptions& o) {
  say(o, "[8/9] calming the boil of the kid's sketchy line art, 22 frames, reductions 0.5 and 1");
  CalmJobOptions options;
  for (const auto& f : list_frames(o.data / "kid" / "sketchy" / "frames"))
    if (options.frames.size() < kDemoCalmFrames) options.frames.push_back(f);
  options.reductions = {0.5, 1.0};
  options.output = o.output / "kid_calm";
  const CalmJobSummary s = run_calm_job(options);
  say(o, "      %zu frames vectorized in %.2f s, calmed at two reductions in %.2f s", s.frames, s.read_seconds,
      s.calm_seconds);
  return {{"kid_calm/manifest.json", "calmed frames"}, {"kid_calm/preview.gif", "preview"}, {"kid_calm/onion.png", "preview"}};
}

// Stage 9: a new clip from the kid library of stage 2, no step above 3 px, its jumps filled.
std::vector<DemoOutput> resequence_stage(const DemoJobOptions& o) {
  say(o, "[9/9] re-sequencing the kid library: frame_0000 to frame_0060 via frame_0040, 24 frames, no step above 3 px");
  ResequenceOptions options;
  options.library = o.output / "kid_library";
  options.output = o.output / "kid_resequence";
  options.from = "frame_0000", options.to = "frame_0060", options.via = {"frame_0040"};
  options.frames = 24;
  options.max_jump = 3;
  const ResequenceSummary s = run_resequence_job(options);
  say(o, "      %zu frames (%zu inbetweens), %zu jumps above 3 px, %zu filled; largest step %.2f px; %.2f s", s.frames,
      s.inbetweens, s.jumps, s.filled, s.largest_step, s.index_seconds + s.fill_seconds + s.write_seconds);
  return {{"kid_resequence/sequence.json", "re-sequenced clip"}, {"kid_resequence/map.png", "preview"},
          {"kid_resequence/preview.gif", "preview"}};
}

}  // namespace

std::vector<DemoOutput> run_demo_job(const DemoJobOptions& o) {
  std::vector<DemoOutput> outputs;
  for (const auto stage : {character_library_stage, contour_stage, inbetween_stage, vectorize_stage, tween_stage, calm_stage,
                            resequence_stage}) {
    const std::vector<DemoOutput> written = stage(o);
    outputs.insert(outputs.end(), written.begin(), written.end());
  }
  nlohmann::json listed = nlohmann::json::array();
  for (const DemoOutput& d : outputs) listed.push_back({{"path", d.path}, {"kind", d.kind}});
  write_json(o.output / "manifest.json", {{"format", "celkit-demo"}, {"outputs", listed}});
  return outputs;
}

}  // namespace celkit::pipeline
