#pragma once
// `celkit demo`: every job on the demo data in data/, end to end, in eight stages:
//   1-3  the kid's character library: an SVM trained on the scribbles of frames 0, 30, 60, all
//        61 frames segmented, the masks scored against the true masks;
//   4    contour inbetweens of the kid's layers between keys 0 and 60 (t = 0.25, 0.5, 0.75);
//   5    raster inbetweens of the same keys (contours + elastic registration);
//   6    the kid's key 0 line art vectorized into a stroke graph;
//   7    vector inbetweens of the line art of keys 0 and 60 along spirals;
//   8    the boil of the kid's sketchy line art calmed (its first 22 frames, reductions 0.5, 1).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <celkit/core/progress.h>

namespace celkit::pipeline {

struct DemoJobOptions {
  std::filesystem::path data;                    // the repository's data/ folder
  std::filesystem::path output = "celkit-demo";
  int jobs = 0;                                  // library frames in parallel (0 = all cores)
  std::function<void(const std::string&)> say;   // one line per stage and per result, if set
  Progress library_progress;                     // the library build's frames
};

struct DemoOutput {
  std::string path;  // relative to the output folder
  std::string kind;
};

// Writes the stages' folders and OUTPUT/manifest.json listing them; returns what it lists.
// Throws InputError if the demo data is not found under `data`.
std::vector<DemoOutput> run_demo_job(const DemoJobOptions& options);

}  // namespace celkit::pipeline
