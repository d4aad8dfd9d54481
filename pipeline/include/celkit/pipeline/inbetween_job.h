#pragma once
// `celkit inbetween`: two keys of a character (cutouts) and their layer partitions in, per
// inbetween time an RGBA image out (de Juan & Bodenheimer Sec. 4), with a preview strip.
#include <filesystem>
#include <string>
#include <vector>

#include <celkit/pipeline/layer_keys.h>
#include <celkit/pipeline/raster_inbetween.h>

namespace celkit::pipeline {

struct InbetweenJobOptions : LayerJobOptions {
  RasterInbetweenOptions inbetween;
};

struct InbetweenJobSummary {
  std::vector<double> ts;
  std::size_t layers = 0;
  double fit_seconds = 0;     // contours and registrations, all layers
  double render_seconds = 0;  // every inbetween
  std::filesystem::path preview;
};

// Writes into `output`, every file atomically:
//   inbetween_NN.png (.exr for float keys)  the RGBA inbetween at t_NN, the keys' bit depth
//   preview.png    key A, the inbetweens, key B side by side, and an onion skin of them all
//   manifest.json  inputs, timing, per layer the registrations (crop, rigid motion, steps,
//                  distances) and per t the texture used with its Hausdorff distances, and the
//                  outputs (path, kind, t)
// Throws InputError for bad input (naming the file), NumericError if a fit or registration fails.
InbetweenJobSummary run_inbetween_job(const InbetweenJobOptions& options);

}  // namespace celkit::pipeline
