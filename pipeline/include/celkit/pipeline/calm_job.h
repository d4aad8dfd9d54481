#pragma once
// `celkit calm`: temporal noise control for a sketchy (boiling) sequence (Noris et al.; calm/).
#include <filesystem>
#include <string>
#include <vector>

#include <celkit/calm/noise_control.h>
#include <celkit/core/progress.h>
#include <celkit/core/stroke_graph.h>

namespace celkit::pipeline {

// A sequence's frames: stroke-graph JSONs, SVG centrelines or line-art rasters (vectorized with
// consolidation off: a sketch's strokes are its style, not overdraw to merge), or one folder of
// them (in name order). Vectorizing reports to `progress`. Throws InputError naming the file.
std::vector<StrokeGraph> read_calm_frames(const std::vector<std::filesystem::path>& inputs,
                                          std::vector<std::filesystem::path>* paths = nullptr,
                                          const Progress& progress = {});

struct CalmJobOptions {
  std::vector<std::filesystem::path> frames;
  std::filesystem::path output;
  std::vector<double> reductions{1.0};  // each in [0, 1]
  std::vector<std::string> keys;        // stems of the representative frames; empty: the window
  std::filesystem::path edits;          // optional calm edits (calm/calm_edits.h): motion pins
  calm::CalmOptions calm;
  Progress progress;
};

struct CalmJobSummary {
  std::size_t frames = 0;
  std::vector<int> representatives;
  double read_seconds = 0, calm_seconds = 0, write_seconds = 0;
  std::filesystem::path onion, preview;
};

// Writes into `output`, every file atomically:
//   reduction_RRR/STEM.json / .svg / .png   each frame at each reduction (RRR its percentage):
//                                           stroke graph, variable-width SVG, line art
//   onion.png     five consecutive frames from the middle of the sequence over one another,
//                 older lighter (the paper's figures), one panel per reduction after the input's
//   preview.gif   the sequence animated at 12 frames per second, the same panels side by side
//   manifest.json inputs, representative frames, reductions, outputs (path, kind, frame, reduction)
// Throws InputError for bad input (naming the file or the fault).
CalmJobSummary run_calm_job(const CalmJobOptions& options);

}  // namespace celkit::pipeline
