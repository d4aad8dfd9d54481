#pragma once
// `celkit eval segment`: masks against true masks, matched by file stem.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace celkit::pipeline {

struct MaskScore {
  std::string frame;  // file stem
  double iou = 0;
};

// How far a library's touch-up flags can be trusted: flagged frames against truly bad ones
// (IoU below the threshold), over the frames that have a true mask.
struct FlagScores {
  std::size_t flagged = 0;       // frames with any flag
  std::size_t bad = 0;           // frames below the threshold
  std::size_t flagged_bad = 0;   // both
  std::optional<double> precision() const;  // flagged_bad / flagged; none if nothing is flagged
  std::optional<double> recall() const;     // flagged_bad / bad; none if nothing is bad
};

struct SegmentationScores {
  std::vector<MaskScore> frames;      // in stem order
  double mean_iou = 0, min_iou = 0;
  std::string min_frame;
  double threshold = 0;
  std::vector<std::string> below;     // stems with IoU < threshold
  std::vector<std::string> unmatched; // masks without a true mask
  std::optional<FlagScores> flags;    // when `masks` is a library OUTDIR with a manifest
};

// `masks` is a folder of masks, or a library OUTDIR (its masks/ folder is used, and its
// manifest's flags are scored against the IoU); `truth` a folder of true masks (nonzero or, with an alpha channel, alpha > half = character). Throws InputError
// if no mask has a true mask or a pair differs in size.
SegmentationScores evaluate_segmentation(const std::filesystem::path& masks, const std::filesystem::path& truth,
                                         double threshold);

nlohmann::json to_json(const SegmentationScores& scores);

}  // namespace celkit::pipeline
