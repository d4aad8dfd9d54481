#pragma once
// `celkit eval calm`: temporal noise control scored against the clean frames the sketchy ones
// were made from, with its two baselines (calm_baselines.h) in the same run. Per method:
//   temporal noise  the mean AnimeInbet Chamfer distance (evaluate_tween.h) between consecutive
//                   output frames, beside the truth's own;
//   fidelity        the mean Chamfer distance of each output frame to its clean frame.
// celkit is scored at reductions 0, 0.25, 0.5, 0.75 and 1; the input rasters as given too.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <celkit/calm/noise_control.h>
#include <celkit/core/progress.h>

namespace celkit::pipeline {

struct CalmScore {
  std::string method;
  double reduction = -1;  // celkit's rows; -1 for the others
  double noise = 0, fidelity = 0;
};

struct CalmComparison {
  std::size_t frames = 0;
  double truth_noise = 0;
  std::vector<CalmScore> scores;  // the input, celkit by reduction, the baselines
  double calm_seconds_per_frame = 0;  // both passes' set-up and one reduction, per frame
};

// `frames`: the sketchy sequence (a folder or files, as read_calm_frames takes); `truth`: a
// folder with a clean frame of the same stem and size for each. Throws InputError naming what
// is missing.
CalmComparison compare_calm(const std::vector<std::filesystem::path>& frames, const std::filesystem::path& truth,
                            const calm::CalmOptions& options = {}, const Progress& progress = {});

// {"frames", "truth_noise", "seconds_per_frame", "methods": [{"method", "reduction"?, "noise", "fidelity"}]}
nlohmann::json to_json(const CalmComparison& comparison);

}  // namespace celkit::pipeline
