#pragma once
// The inputs the layer jobs share (`celkit contour`, `celkit inbetween`, `celkit eval inbetween`):
// two keys of a character, their layer partitions, the layers' names and paint order, and the
// edits file's contour part (Sec. 4.2 guidance). One reader with one set of checks serves them all.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <opencv2/core/mat.hpp>

#include <celkit/contour/layer_edits.h>
#include <celkit/contour/layer_partition.h>
#include <celkit/core/progress.h>

namespace celkit::pipeline {

struct LayerKeyFiles {
  std::filesystem::path key_a, key_b;        // the key images (cutouts, any depth)
  std::filesystem::path layers_a, layers_b;  // label PNGs
  std::filesystem::path layer_names;         // optional JSON: names and paint order
  std::filesystem::path edits;               // optional JSON: ICP pairs, constraint points
};

struct LayerKeys {
  cv::Mat key_a, key_b;
  contour::LayerPartition layers_a, layers_b;
  std::map<int, contour::LayerEdits> edits;  // by layer id; empty without an edits file
};

// What every layer job (contour, inbetween) takes besides its own options.
struct LayerJobOptions {
  LayerKeyFiles keys;
  std::string timing = "even:3";  // timing.h
  std::filesystem::path output;   // the output folder
  Progress progress;              // one unit per layer fitted
};

// The manifest fields a layer job's run shares: its key and layer files, timing and t values.
nlohmann::json layer_job_record(const LayerJobOptions& options, const std::vector<double>& ts);

// Reads every file. Throws InputError naming the file at fault: an unreadable file, keys of
// different sizes, channel counts or bit depths, or a layer image of another size than its key.
LayerKeys read_layer_keys(const LayerKeyFiles& files);

}  // namespace celkit::pipeline
