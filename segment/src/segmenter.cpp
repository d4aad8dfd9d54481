#include <celkit/segment/segmenter.h>

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <celkit/core/error.h>

#include <opencv2/core.hpp>

namespace celkit::segment {

namespace {
constexpr std::pair<Method, const char*> kMethodNames[] = {
    {Method::Paper, "paper"}, {Method::Exposure, "exposure"}, {Method::LineArt, "line-art"}, {Method::Auto, "auto"}};
}  // namespace

Method auto_method(const SegmentationModel& model) {
  return model.ink_coverage && *model.ink_coverage < kLineArtCoverage ? Method::LineArt : Method::Exposure;
}

std::string to_string(Method method) {
  for (const auto& [m, name] : kMethodNames)
    if (m == method) return name;
  return "paper";
}

Method parse_method(const std::string& name) {
  for (const auto& [m, known] : kMethodNames)
    if (name == known) return m;
  throw InputError("unknown segmentation method \"" + name + "\" (expected paper, exposure, line-art or auto)");
}

Segmenter::Segmenter(SegmentationModel model, Classification classification, Method method,
                     const LineArtFillOptions& line_art)
    : model_(std::move(model)),
      classifier_(model_.svm.libsvm_model, feature_count(model_.features)),
      classification_(classification),
      method_(method == Method::Auto ? auto_method(model_) : method),
      line_art_(line_art) {
  if (method_ != Method::Paper && !model_.exposure)
    throw InputError("the model records no exposure statistics: train it again, or use the paper's method");
  if (classification_ == Classification::Tabulated && model_.features == FeatureSet::Rgb)
    table_ = std::make_unique<DecisionTable>(classifier_);
}

cv::Mat Segmenter::classify(const cv::Mat& frame, const cv::Mat& flow) const {
  const cv::Mat rgb = method_ != Method::Paper ? match_exposure(to_rgb(frame), *model_.exposure) : to_rgb(frame);
  if (table_) return table_->classify(rgb);
  if (needs_flow() && (flow.type() != CV_32FC1 || flow.size() != frame.size()))
    throw InputError("the model uses rgb+flow features but no flow of the frame's size was given");
  // Per pixel, in libsvm's arithmetic (a flow model has no table): rows in parallel (TBB, in the
  // caller's task arena). libsvm's own svm_predict, the paper's baseline, runs as the paper ran
  // it, one pixel after another (a grain of every row: one task).
  cv::Mat mask(frame.size(), CV_8U);
  const int grain = classification_ == Classification::Libsvm ? std::max(1, rgb.rows) : 1;
  tbb::parallel_for(tbb::blocked_range<int>(0, rgb.rows, grain), [&](const tbb::blocked_range<int>& rows) {
    double x[4];
    for (int y = rows.begin(); y < rows.end(); ++y) {
      std::uint8_t* out = mask.ptr<std::uint8_t>(y);
      for (int c = 0; c < rgb.cols; ++c) {
        const auto f = rgb_feature(rgb, c, y);
        std::copy(f.begin(), f.end(), x);
        if (needs_flow()) x[3] = flow.at<float>(y, c) / model_.flow_scale;
        const bool character =
            classification_ == Classification::Libsvm ? classifier_.predict_libsvm(x) : classifier_.is_character(x);
        out[c] = character ? 255 : 0;
      }
    }
  });
  return mask;
}

double SegmentReport::confidence() const {
  const double decided = static_cast<double>(area + morphology.removed_area);
  if (decided <= 0) return 1;
  return 1 - static_cast<double>(morphology.removed_area + morphology.filled_area) / decided;
}

cv::Mat Segmenter::segment(const cv::Mat& frame, const cv::Mat& flow, const MorphologyOptions& morphology,
                           SegmentReport* report) const {
  SegmentReport local;
  cv::Mat mask = classify(frame, flow);
  if (method_ == Method::LineArt) mask = fill_line_art(mask, line_art_, &local.line_art);
  mask = clean_mask(mask, morphology, &local.morphology);
  local.area = cv::countNonZero(mask);
  if (method_ == Method::LineArt) mask = grow_outline(mask, line_art_);
  if (report) *report = local;
  return mask;
}

}  // namespace celkit::segment
