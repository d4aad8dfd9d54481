// celkit segment train --frame F --labels L [--frame F --labels L ...] [--features rgb|rgb+flow] -o MODEL.json
#include <cmath>
#include <cstdio>

#include <celkit/core/error.h>
#include <celkit/pipeline/train_job.h>

#include "commands.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutTrain =
    "Train a C-SVM (RBF kernel, libsvm) on labelled pixels of 1-3 reference frames; C and gamma by grid "
    "search with k-fold cross-validation (de Juan & Bodenheimer Sec. 3)";

struct TrainArguments {
  pipeline::TrainJobOptions job;
  std::vector<std::filesystem::path> frames, labels;  // paired in order
  std::string features = "rgb";
  std::string grid = "full";
};

void run_train(TrainArguments& a) {
  if (!a.frames.empty() && a.frames.size() != a.labels.size())
    throw InputError("give one --labels per --frame (" + std::to_string(a.frames.size()) + " frames, " +
                     std::to_string(a.labels.size()) + " label files)");
  for (std::size_t i = 0; i < a.labels.size(); ++i)
    a.job.frames.push_back({a.frames.empty() ? std::filesystem::path() : a.frames[i], a.labels[i]});
  a.job.train.features = segment::parse_feature_set(a.features);
  a.job.train.grid.coarse_to_fine = a.grid == "coarse-to-fine";
  const pipeline::TrainJobSummary s = pipeline::run_train_job(a.job);
  const segment::TrainedSvm& svm = s.model.svm;
  std::printf("trained %s model on %d character + %d background samples from %zu frame(s) in %.2f s\n",
              a.features.c_str(), svm.character_samples, svm.background_samples, a.job.frames.size(), s.seconds);
  std::printf("C = 2^%g, gamma = 2^%g, %d-fold CV accuracy %.4f, %d support vectors -> %s\n", std::log2(svm.c),
              std::log2(svm.gamma), svm.folds, svm.cv_accuracy, svm.support_vectors, a.job.output.c_str());
  std::printf("the character class covers %.0f %% of its silhouette on the training frames: %s (library build "
              "--method auto runs %s)\n",
              100 * s.model.ink_coverage.value_or(1),
              s.auto_method == segment::Method::LineArt ? "line art" : "painted cels",
              segment::to_string(s.auto_method).c_str());
}

}  // namespace

void add_segment_command(CLI::App& app) {
  CLI::App* segment = app.add_subcommand("segment", "Character segmentation: train an SVM colour model");
  segment->require_subcommand(1);
  const auto [train, a] = add_command<TrainArguments>(*segment, "train", kAboutTrain, run_train);
  segment::TrainOptions& o = a->job.train;
  train->add_option("--frame", a->frames, "Reference frame (repeat; pairs with --labels in order)");
  train->add_option("--labels", a->labels,
                    "Labels of that frame: scribble image (pure red = character, pure blue = background) or "
                    "JSON {\"frame\", \"character\": [[x,y]..], \"background\": [[x,y]..]}")
      ->required();
  train->add_option("--features", a->features, "Feature set: rgb, or rgb+flow (adds Lucas-Kanade flow magnitude "
                                               "from the adjacent frames in the frame's folder)")
      ->check(CLI::IsMember({"rgb", "rgb+flow"}))
      ->capture_default_str();
  train->add_option("--flow-scale", o.flow_scale, "Flow magnitude (px/frame) that maps to feature value 1")
      ->check(CLI::Range(1e-2, 1e3))
      ->capture_default_str();
  train->add_option("--folds", o.grid.folds, "Cross-validation folds")->check(CLI::Range(2, 50))->capture_default_str();
  train->add_option("--grid", a->grid,
                    "full: cross-validate every (C, gamma) of the grid; coarse-to-fine: every other point, then "
                    "the points around the best of those")
      ->check(CLI::IsMember({"full", "coarse-to-fine"}))
      ->capture_default_str();
  train->add_option("--max-samples", o.grid.max_samples_per_class, "Most samples used per class (evenly subsampled)")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  train->add_option("-o,--output", a->job.output, "Model file to write (JSON)")->required();
}

}  // namespace celkit::cli
