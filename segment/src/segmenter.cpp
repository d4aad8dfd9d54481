#include <celkit/segment/segmenter.h>

#include <celkit/core/error.h>

namespace celkit::segment {

std::string to_string(Method method) { return method == Method::Exposure ? "exposure" : "paper"; }

Method parse_method(const std::string& name) {
  if (name == "paper") return Method::Paper;
  if (name == "exposure") return Method::Exposure;
  throw InputError("unknown segmentation method \"" + name + "\" (expected paper or exposure)");
}

Segmenter::Segmenter(SegmentationModel model, Classification classification, Method method)
    : model_(std::move(model)),
      classifier_(model_.svm.libsvm_model, feature_count(model_.features)),
      classification_(classification),
      method_(method) {
  if (method_ == Method::Exposure && !model_.exposure)
    throw InputError("the model records no exposure statistics: train it again, or use the paper's method");
  if (classification_ == Classification::Tabulated && model_.features == FeatureSet::Rgb)
    table_ = std::make_unique<DecisionTable>(classifier_);
}

cv::Mat Segmenter::classify(const cv::Mat& frame, const cv::Mat& flow) const {
  const cv::Mat rgb = method_ == Method::Exposure ? match_exposure(to_rgb(frame), *model_.exposure) : to_rgb(frame);
  if (table_) return table_->classify(rgb);
  if (needs_flow() && (flow.type() != CV_32FC1 || flow.size() != frame.size()))
    throw InputError("the model uses rgb+flow features but no flow of the frame's size was given");
  cv::Mat mask(frame.size(), CV_8U);
  double x[4];
  for (int y = 0; y < rgb.rows; ++y) {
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
  return mask;
}

}  // namespace celkit::segment
