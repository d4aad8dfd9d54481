#pragma once
// `celkit eval repair`: named frames of a library treated as damaged, remade by repair_job.h,
// and each scored against its true frame (evaluate_inbetween.h: IoU, PSNR and SSIM inside the
// silhouettes), with what a user would do otherwise scored in the same run from the same two
// good frames: holding the nearer, the cross-dissolve, the SDF blend and DIS midpoint warping.
//
// The true frame of a stem: TRUTH/<stem>.png. An RGBA image is the true cutout; a mask is the
// true silhouette over the frame's own scan (the library's record of its input), or over the
// library's cutout when the scan is gone. Frames without a true frame are damaged and repaired
// with the others (a hole of five frames with the middle one known, say) but not scored.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <celkit/pipeline/evaluate_inbetween.h>
#include <celkit/pipeline/repair_job.h>

namespace celkit::pipeline {

struct FrameRepairScores {
  std::string stem, a, b;  // the frame, and the good frames it was remade from
  double t = 0;
  std::vector<MethodScores> methods;  // celkit first, then score_baselines' order
};

struct RepairComparison {
  std::vector<FrameRepairScores> frames;
  std::vector<MethodScores> mean;     // per method, the mean over the frames
  double seconds = 0;                 // celkit's repair of all the frames
};

// Throws InputError naming the file: a stem not in the library, no truth at all or a mis-sized one, a
// frame with a good frame on one side only (nothing to inbetween).
RepairComparison compare_repair(const std::filesystem::path& library, const std::filesystem::path& truth,
                                const std::vector<std::string>& frames, const RasterInbetweenOptions& options = {},
                                int weave_window = kWeaveWindow);

// {"frames": [{"stem", "a", "b", "t", "methods": [...]}], "mean": [...], "seconds"}; methods as
// evaluate_inbetween.h's to_json.
nlohmann::json to_json(const RepairComparison& comparison);

}  // namespace celkit::pipeline
