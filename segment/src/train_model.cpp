#include <celkit/segment/train_model.h>

#include <optional>

#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>
#include <celkit/core/image_io.h>
#include <celkit/segment/labels.h>
#include <celkit/segment/line_art_fill.h>
#include <celkit/segment/segmenter.h>

namespace celkit::segment {
namespace fs = std::filesystem;
namespace {

cv::Mat frame_flow(const fs::path& frame_path, const cv::Mat& frame) {
  const AdjacentFrames adjacent = adjacent_frames(frame_path);
  std::optional<cv::Mat> previous, next;
  if (adjacent.previous) previous = read_image(*adjacent.previous);
  if (adjacent.next) next = read_image(*adjacent.next);
  if (!previous && !next)
    throw InputError(frame_path.string() + ": rgb+flow needs the adjacent frames of its sequence in its folder");
  try {
    return flow_magnitude(previous ? &*previous : nullptr, frame, next ? &*next : nullptr);
  } catch (const InputError& e) {
    throw InputError(frame_path.string() + ": " + e.what());
  }
}

// The ink coverage (line_art_fill.h) of the model's character class, the mean over the training
// frames, each classified with exposure matching as a library build would. At half size, pixel
// by pixel: coverage is a ratio of areas and the cut's rule is free of scale, and this way the
// model's decision table need not be built.
double training_ink_coverage(const SegmentationModel& model, const std::vector<std::pair<cv::Mat, cv::Mat>>& frames) {
  const Segmenter segmenter(model, Classification::Libsvm, Method::Exposure);
  double sum = 0;
  for (const auto& [frame, flow] : frames) {
    cv::Mat small_frame, small_flow;
    cv::resize(frame, small_frame, {}, 0.5, 0.5, cv::INTER_AREA);
    if (!flow.empty()) cv::resize(flow, small_flow, small_frame.size(), 0, 0, cv::INTER_AREA);
    sum += ink_coverage(segmenter.classify(small_frame, small_flow));
  }
  return sum / static_cast<double>(frames.size());
}

}  // namespace

SegmentationModel train_model(const std::vector<TrainingFrame>& frames, const TrainOptions& options) {
  if (frames.empty()) throw InputError("training needs at least one labelled frame");
  SegmentationModel model;
  model.features = options.features;
  model.flow_scale = options.flow_scale;
  TrainingSamples samples;
  samples.dimensions = feature_count(options.features);
  std::optional<cv::Size> size;
  std::vector<ChannelStats> exposures;
  std::vector<std::pair<cv::Mat, cv::Mat>> references;  // each frame and its flow
  for (const TrainingFrame& entry : frames) {
    const fs::path frame_path = entry.frame.empty() ? read_labels(entry.labels).frame : entry.frame;
    if (frame_path.empty()) throw InputError(entry.labels.string() + ": no frame given for these labels");
    const cv::Mat frame = read_image(frame_path);
    if (size && *size != frame.size())
      throw InputError(frame_path.string() + ": reference frames differ in size");
    size = frame.size();
    const FrameLabels labels = read_labels(entry.labels, frame.size());  // checks size and points
    const cv::Mat rgb = to_rgb(frame);
    exposures.push_back(channel_stats(rgb));
    const cv::Mat flow = options.features == FeatureSet::RgbFlow ? frame_flow(frame_path, frame) : cv::Mat();
    for (const auto& [points, label] : {std::pair{&labels.character, +1}, std::pair{&labels.background, -1}}) {
      for (const cv::Point& p : *points) {
        const auto f = rgb_feature(rgb, p.x, p.y);
        samples.x.insert(samples.x.end(), f.begin(), f.end());
        if (!flow.empty()) samples.x.push_back(flow.at<float>(p) / options.flow_scale);
        samples.y.push_back(label);
      }
      (label > 0 ? model.labelled_character : model.labelled_background) += static_cast<int>(points->size());
    }
    model.training_frames.push_back(frame_path.string());
    references.emplace_back(frame, flow);
  }
  if (model.labelled_character < 2 || model.labelled_background < 2) {
    std::string names;
    for (const TrainingFrame& entry : frames) names += (names.empty() ? "" : ", ") + entry.labels.string();
    throw InputError(names + ": the labels need at least 2 pixels of each class (character, background); they "
                     "have " + std::to_string(model.labelled_character) + " and " +
                     std::to_string(model.labelled_background));
  }
  model.exposure = mean_stats(exposures);
  model.svm = train_svm(samples, options.grid);
  model.ink_coverage = training_ink_coverage(model, references);
  return model;
}

}  // namespace celkit::segment
