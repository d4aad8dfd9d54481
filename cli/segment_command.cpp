// celkit segment train --frame F --labels L [--frame F --labels L ...] [--features rgb|rgb+flow] -o MODEL.json
#include <cmath>
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include <celkit/core/error.h>
#include <celkit/pipeline/train_job.h>

#include "commands.h"

namespace celkit::cli {
namespace {

struct TrainArguments {
  std::vector<std::string> frames, labels;
  std::string features = "rgb";
  std::string output;
  double flow_scale = 8.0;
  int folds = 5;
  std::size_t max_samples = 1000;
};

void run_train(const TrainArguments& a) {
  pipeline::TrainJobOptions job;
  if (!a.frames.empty() && a.frames.size() != a.labels.size())
    throw InputError("give one --labels per --frame (" + std::to_string(a.frames.size()) + " frames, " +
                     std::to_string(a.labels.size()) + " label files)");
  for (std::size_t i = 0; i < a.labels.size(); ++i)
    job.frames.push_back({a.frames.empty() ? std::filesystem::path() : std::filesystem::path(a.frames[i]), a.labels[i]});
  job.train.features = segment::parse_feature_set(a.features);
  job.train.flow_scale = a.flow_scale;
  job.train.grid.folds = a.folds;
  job.train.grid.max_samples_per_class = a.max_samples;
  job.output = a.output;
  const pipeline::TrainJobSummary s = pipeline::run_train_job(job);
  const segment::SegmentationModel& model = s.model;
  std::printf("trained %s model on %d character + %d background samples from %zu frame(s) in %.2f s\n",
              a.features.c_str(), model.svm.character_samples, model.svm.background_samples, job.frames.size(), s.seconds);
  std::printf("C = 2^%g, gamma = 2^%g, %d-fold CV accuracy %.4f, %d support vectors -> %s\n", std::log2(model.svm.c),
              std::log2(model.svm.gamma), model.svm.folds, model.svm.cv_accuracy, model.svm.support_vectors,
              a.output.c_str());
}

}  // namespace

void add_segment_command(CLI::App& app) {
  CLI::App* segment = app.add_subcommand("segment", "Character segmentation: train an SVM colour model");
  segment->require_subcommand(1);
  CLI::App* train = segment->add_subcommand(
      "train",
      "Train a C-SVM (RBF kernel, libsvm) on labelled pixels of 1-3 reference frames; C and gamma by grid "
      "search with k-fold cross-validation (de Juan & Bodenheimer Sec. 3)");
  auto args = std::make_shared<TrainArguments>();
  train->add_option("--frame", args->frames, "Reference frame (repeat; pairs with --labels in order)");
  train->add_option("--labels", args->labels,
                    "Labels of that frame: scribble image (pure red = character, pure blue = background) or "
                    "JSON {\"frame\", \"character\": [[x,y]..], \"background\": [[x,y]..]}")
      ->required();
  train->add_option("--features", args->features, "Feature set: rgb, or rgb+flow (adds Lucas-Kanade flow magnitude "
                                                  "from the adjacent frames in the frame's folder)")
      ->check(CLI::IsMember({"rgb", "rgb+flow"}))
      ->capture_default_str();
  train->add_option("--flow-scale", args->flow_scale, "Flow magnitude (px/frame) that maps to feature value 1")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  train->add_option("--folds", args->folds, "Cross-validation folds")->check(CLI::Range(2, 50))->capture_default_str();
  train->add_option("--max-samples", args->max_samples, "Most samples used per class (evenly subsampled)")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  train->add_option("-o,--output", args->output, "Model file to write (JSON)")->required();
  train->callback([args] { run_train(*args); });
}

}  // namespace celkit::cli
