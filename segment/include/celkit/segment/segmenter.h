#pragma once
// Applying a segmentation model to frames (de Juan & Bodenheimer Sec. 3): "the output of
// classification are the predicted labels for each pixel, which become the resulting binary
// segmentation mask". One-shot segment() and a Segmenter that builds its decision table once.
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

#include <celkit/segment/decision_table.h>
#include <celkit/segment/line_art_fill.h>
#include <celkit/segment/morphology.h>
#include <celkit/segment/segmentation_model.h>
#include <celkit/segment/svm_classifier.h>

namespace celkit::segment {

enum class Classification {
  Tabulated,  // RGB: the exact decision table; RGB+flow: the decision function per pixel
  Libsvm,     // libsvm's svm_predict per pixel (the paper's method; for checking)
};

// The steps from a frame to its mask.
enum class Method {
  Paper,     // de Juan & Bodenheimer Sec. 3 as written: colour SVM, region selection, hole filling
  Exposure,  // the same, each frame's channels matched to the training frames' exposure first (exposure.h)
  LineArt,   // line drawings: exposure matching, the SVM finds the ink, the region the ink encloses
             // is filled across gaps (line_art_fill.h), region selection, the outline margin
  Auto,      // LineArt if the model's ink covers less than kLineArtCoverage of its silhouette on the
             // training frames, else Exposure (and Exposure for models that did not record it)
};

// Below this ink coverage (segmentation_model.h) a model is taken for line art: midway between
// the drawings' 0.38-0.68 and the cels' 0.98-1.
inline constexpr double kLineArtCoverage = 0.85;

// What the steps after classification did to one frame.
struct SegmentReport {
  MorphologyReport morphology;
  LineArtFillReport line_art;  // line-art only
  long area = 0;               // pixels of the mask after clean-up (before the outline margin)

  // The fraction of the mask, and of what clean-up dropped, that the classifier (and the
  // line-art cut) decided and clean-up left as it was: 1 - (dropped + filled) / (area + dropped).
  // A frame whose mask clean-up had to redo in good part (a limb lost to holes, the background
  // bleeding in) scores low. 1 for an empty frame.
  double confidence() const;
};

// The method Auto stands for with `model`.
Method auto_method(const SegmentationModel& model);

// "paper", "exposure", "line-art" and "auto", the names the CLI and the library manifest use.
std::string to_string(Method method);
Method parse_method(const std::string& name);  // throws InputError for another name

class Segmenter {
 public:
  // Throws InputError if the model's libsvm text does not fit its feature set.
  explicit Segmenter(SegmentationModel model, Classification classification = Classification::Tabulated,
                     Method method = Method::Paper, const LineArtFillOptions& line_art = {});
  Segmenter(const Segmenter&) = delete;
  Segmenter& operator=(const Segmenter&) = delete;

  const SegmentationModel& model() const { return model_; }
  Method method() const { return method_; }  // as run: Auto is resolved
  bool needs_flow() const { return model_.features == FeatureSet::RgbFlow; }
  const DecisionTable* table() const { return table_.get(); }

  // Per-pixel classification of a frame (any celkit image; grey replicated, alpha ignored).
  // `flow` is the flow magnitude map (flow_magnitude(), CV_32F, the frame's size), required by
  // RGB+flow models and ignored otherwise. Returns CV_8U, 255 = character.
  // Throws InputError if the flow is missing or of another size.
  cv::Mat classify(const cv::Mat& frame, const cv::Mat& flow = {}) const;

  // The frame's mask by the method's steps: classify(), then (line-art) the fill, then
  // region selection and hole filling with `morphology`, then (line-art) the outline margin.
  // Returns CV_8U 0/255. Throws as classify().
  cv::Mat segment(const cv::Mat& frame, const cv::Mat& flow, const MorphologyOptions& morphology,
                  SegmentReport* report = nullptr) const;

 private:
  SegmentationModel model_;
  SvmClassifier classifier_;
  std::unique_ptr<DecisionTable> table_;  // RGB models with the tabulated method
  Classification classification_;
  Method method_;
  LineArtFillOptions line_art_;
};

}  // namespace celkit::segment
