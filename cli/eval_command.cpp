// celkit eval segment --masks DIR --truth DIR [--threshold X] [--json]
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <celkit/pipeline/evaluate_segmentation.h>

#include "commands.h"

namespace celkit::cli {
namespace {

struct SegmentEvalArguments {
  std::string masks, truth;
  double threshold = 0.95;
  bool json = false;
};

void run_segment_eval(const SegmentEvalArguments& a) {
  const pipeline::SegmentationScores s = pipeline::evaluate_segmentation(a.masks, a.truth, a.threshold);
  if (a.json) {
    std::printf("%s\n", pipeline::to_json(s).dump().c_str());
    return;
  }
  for (const pipeline::MaskScore& f : s.frames) std::printf("%-32s IoU %.4f\n", f.frame.c_str(), f.iou);
  std::printf("frames %zu  mean IoU %.4f  min IoU %.4f (%s)\n", s.frames.size(), s.mean_iou, s.min_iou,
              s.min_frame.c_str());
  std::printf("below %.3f: %zu frame(s)", s.threshold, s.below.size());
  for (const std::string& f : s.below) std::printf(" %s", f.c_str());
  std::printf("\n");
  if (!s.unmatched.empty()) std::printf("masks without a true mask: %zu\n", s.unmatched.size());
}

}  // namespace

void add_eval_command(CLI::App& app) {
  CLI::App* eval = app.add_subcommand("eval", "Measure results against ground truth");
  eval->require_subcommand(1);
  CLI::App* segment = eval->add_subcommand("segment", "Masks against true masks: IoU per frame, mean, minimum");
  auto args = std::make_shared<SegmentEvalArguments>();
  segment->add_option("--masks", args->masks, "Folder of masks, or a library folder (uses its masks/)")->required();
  segment->add_option("--truth", args->truth, "Folder of true masks, matched by file stem")->required();
  segment->add_option("--threshold", args->threshold, "List frames with IoU below this")->capture_default_str();
  segment->add_flag("--json", args->json, "Print one JSON object instead of text");
  segment->callback([args] { run_segment_eval(*args); });
}

}  // namespace celkit::cli
