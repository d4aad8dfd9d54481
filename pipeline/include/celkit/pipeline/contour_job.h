#pragma once
// `celkit contour`: two keys of a character and their layer partitions in, per inbetween time a
// label image of all layers, the contour polylines (JSON and SVG), and one overlay sheet out.
#include <filesystem>
#include <string>
#include <vector>

#include <celkit/contour/layer_inbetween.h>
#include <celkit/pipeline/layer_keys.h>

namespace celkit::pipeline {

struct ContourJobOptions : LayerJobOptions {
  contour::ContourOptions contour;
};

struct ContourJobSummary {
  std::vector<double> ts;
  std::size_t layers = 0;
  double fit_seconds = 0, slice_seconds = 0;
  std::filesystem::path overlay;
};

// Writes into `output`, every file atomically:
//   labels_NN.png    the inbetween at t_NN, value = layer id (the partitions' depth)
//   contours_NN.json the layers' closed polylines in image coordinates, with t and the scale
//   contours_NN.svg  the same, filled by the even-odd rule, one colour per layer
//   overlay.png      keys and inbetweens side by side, and an onion skin of every contour
//   manifest.json    what was run: inputs, timing, per-layer fit figures, and the outputs (path,
//                    kind and, for inbetweens, t)
// Throws InputError for bad input (naming the file), NumericError if a fit fails.
ContourJobSummary run_contour_job(const ContourJobOptions& options);

}  // namespace celkit::pipeline
