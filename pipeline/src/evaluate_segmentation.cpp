#include <celkit/pipeline/evaluate_segmentation.h>

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>
#include <celkit/core/image_io.h>
#include <celkit/core/mask_metrics.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;

SegmentationScores evaluate_segmentation(const fs::path& masks, const fs::path& truth, double threshold) {
  const fs::path mask_dir = fs::is_directory(masks / "masks") ? masks / "masks" : masks;
  std::map<std::string, fs::path> truths;
  for (const fs::path& p : list_frames(truth)) truths[p.stem().string()] = p;
  SegmentationScores scores;
  scores.threshold = threshold;
  for (const fs::path& p : list_frames(mask_dir)) {
    const auto it = truths.find(p.stem().string());
    if (it == truths.end()) {
      scores.unmatched.push_back(p.stem().string());
      continue;
    }
    const cv::Mat mine = mask_from_image(read_image(p)), theirs = mask_from_image(read_image(it->second));
    if (mine.size() != theirs.size())
      throw InputError(p.string() + ": size differs from its true mask " + it->second.string());
    scores.frames.push_back({p.stem().string(), iou(mine, theirs)});
  }
  if (scores.frames.empty())
    throw InputError(mask_dir.string() + ": no mask has a true mask of the same name in " + truth.string());
  double sum = 0;
  scores.min_iou = 2;
  for (const MaskScore& s : scores.frames) {
    sum += s.iou;
    if (s.iou < scores.min_iou) scores.min_iou = s.iou, scores.min_frame = s.frame;
    if (s.iou < threshold) scores.below.push_back(s.frame);
  }
  scores.mean_iou = sum / scores.frames.size();
  return scores;
}

nlohmann::json to_json(const SegmentationScores& s) {
  nlohmann::json frames = nlohmann::json::array();
  for (const MaskScore& f : s.frames) frames.push_back({{"frame", f.frame}, {"iou", f.iou}});
  return {{"method", "celkit"},
          {"frames", frames},
          {"count", s.frames.size()},
          {"mean_iou", s.mean_iou},
          {"min_iou", s.min_iou},
          {"min_frame", s.min_frame},
          {"threshold", s.threshold},
          {"below_threshold", s.below},
          {"unmatched", s.unmatched}};
}

}  // namespace celkit::pipeline
