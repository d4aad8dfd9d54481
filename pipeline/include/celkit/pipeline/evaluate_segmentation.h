#pragma once
// `celkit eval segment`: masks against true masks, matched by file stem.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace celkit::pipeline {

struct MaskScore {
  std::string frame;  // file stem
  double iou = 0;
};

struct SegmentationScores {
  std::vector<MaskScore> frames;      // in stem order
  double mean_iou = 0, min_iou = 0;
  std::string min_frame;
  double threshold = 0;
  std::vector<std::string> below;     // stems with IoU < threshold
  std::vector<std::string> unmatched; // masks without a true mask
};

// `masks` is a folder of masks, or a library OUTDIR (its masks/ folder is used); `truth` a folder
// of true masks (nonzero or, with an alpha channel, alpha > half = character). Throws InputError
// if no mask has a true mask or a pair differs in size.
SegmentationScores evaluate_segmentation(const std::filesystem::path& masks, const std::filesystem::path& truth,
                                         double threshold);

nlohmann::json to_json(const SegmentationScores& scores);

}  // namespace celkit::pipeline
