#include <celkit/pipeline/evaluate_segmentation.h>

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>
#include <celkit/core/image_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/pipeline/library_manifest.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

// The library's flags against the scores, if `masks` is a library OUTDIR.
std::optional<FlagScores> score_flags(const fs::path& masks, const SegmentationScores& scores) {
  if (!fs::is_directory(masks / "masks")) return std::nullopt;
  const std::optional<LibraryManifest> manifest = read_manifest(masks);
  if (!manifest) return std::nullopt;
  std::map<std::string, bool> flagged;  // by mask stem
  for (const FrameRecord& r : manifest->frames)
    if (!r.failed()) flagged[fs::path(r.mask).stem().string()] = !r.flags.empty();
  FlagScores f;
  for (const MaskScore& s : scores.frames) {
    const auto it = flagged.find(s.frame);
    const bool is_flagged = it != flagged.end() && it->second, is_bad = s.iou < scores.threshold;
    f.flagged += is_flagged;
    f.bad += is_bad;
    f.flagged_bad += is_flagged && is_bad;
  }
  return f;
}

std::optional<double> ratio(std::size_t part, std::size_t whole) {
  if (whole == 0) return std::nullopt;
  return static_cast<double>(part) / static_cast<double>(whole);
}

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

}  // namespace

std::optional<double> FlagScores::precision() const { return ratio(flagged_bad, flagged); }
std::optional<double> FlagScores::recall() const { return ratio(flagged_bad, bad); }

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
  scores.flags = score_flags(masks, scores);
  return scores;
}

nlohmann::json to_json(const SegmentationScores& s) {
  nlohmann::json frames = nlohmann::json::array();
  for (const MaskScore& f : s.frames) frames.push_back({{"frame", f.frame}, {"iou", f.iou}});
  nlohmann::json doc = {{"method", "celkit"},
          {"frames", frames},
          {"count", s.frames.size()},
          {"mean_iou", s.mean_iou},
          {"min_iou", s.min_iou},
          {"min_frame", s.min_frame},
          {"threshold", s.threshold},
          {"below_threshold", s.below},
          {"unmatched", s.unmatched}};
  if (s.flags)
    doc["flags"] = {{"flagged", s.flags->flagged},
                    {"bad", s.flags->bad},
                    {"flagged_bad", s.flags->flagged_bad},
                    {"precision", optional_json(s.flags->precision())},
                    {"recall", optional_json(s.flags->recall())}};
  return doc;
}

}  // namespace celkit::pipeline
