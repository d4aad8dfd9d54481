#include <celkit/segment/segmentation_model.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/json_io.h>

namespace celkit::segment {

constexpr const char* kFormat = "celkit-segmentation-model";

void save_model(const std::filesystem::path& path, const SegmentationModel& model) {
  const TrainedSvm& svm = model.svm;
  nlohmann::json doc = {
      {"format", kFormat},
      {"version", 1},
      {"features", to_string(model.features)},
      {"scaling", {{"rgb", "channel / full scale of the image depth, clamped to [0,1]"},
                   {"flow_scale_px", model.flow_scale}}},
      {"svm", {{"type", "C-SVC"}, {"kernel", "rbf"}, {"C", svm.c}, {"gamma", svm.gamma},
               {"log2_C", std::log2(svm.c)}, {"log2_gamma", std::log2(svm.gamma)},
               {"cv_accuracy", svm.cv_accuracy}, {"cv_folds", svm.folds}, {"support_vectors", svm.support_vectors}}},
      {"samples", {{"labelled_character", model.labelled_character},
                   {"labelled_background", model.labelled_background},
                   {"used_character", svm.character_samples},
                   {"used_background", svm.background_samples}}},
      {"training_frames", model.training_frames},
      {"exposure", model.exposure ? nlohmann::json{{"mean", model.exposure->mean}, {"deviation", model.exposure->deviation}}
                                  : nlohmann::json()},
      {"ink_coverage", model.ink_coverage ? nlohmann::json(*model.ink_coverage) : nlohmann::json()},
      {"libsvm_model", svm.libsvm_model},
  };
  write_json(path, doc);
}

SegmentationModel load_model(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json(path);
  if (!doc.is_object() || doc.value("format", "") != kFormat)
    throw InputError(path.string() + ": not a celkit segmentation model (run `celkit segment train`)");
  try {
    SegmentationModel model;
    model.features = parse_feature_set(doc.at("features").get<std::string>());
    model.flow_scale = doc.at("scaling").at("flow_scale_px").get<double>();
    const auto& svm = doc.at("svm");
    model.svm.c = svm.at("C").get<double>();
    model.svm.gamma = svm.at("gamma").get<double>();
    model.svm.cv_accuracy = svm.at("cv_accuracy").get<double>();
    model.svm.folds = svm.at("cv_folds").get<int>();
    model.svm.support_vectors = svm.at("support_vectors").get<int>();
    const auto& samples = doc.at("samples");
    model.labelled_character = samples.at("labelled_character").get<int>();
    model.labelled_background = samples.at("labelled_background").get<int>();
    model.svm.character_samples = samples.at("used_character").get<int>();
    model.svm.background_samples = samples.at("used_background").get<int>();
    model.training_frames = doc.at("training_frames").get<std::vector<std::string>>();
    model.svm.libsvm_model = doc.at("libsvm_model").get<std::string>();
    if (const auto e = doc.find("exposure"); e != doc.end() && !e->is_null()) {
      ChannelStats s{e->at("mean").get<std::array<double, 3>>(), e->at("deviation").get<std::array<double, 3>>()};
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(s.mean[k]) || !(s.deviation[k] >= 0) || !std::isfinite(s.deviation[k]))
          throw InputError("exposure statistics must be finite, deviations not negative");
      model.exposure = s;
    }
    if (const auto c = doc.find("ink_coverage"); c != doc.end() && !c->is_null()) {
      model.ink_coverage = c->get<double>();
      if (!(*model.ink_coverage >= 0 && *model.ink_coverage <= 1)) throw InputError("ink_coverage must be in [0, 1]");
    }
    if (!(model.flow_scale > 0)) throw InputError(path.string() + ": flow_scale_px must be positive");
    return model;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": malformed segmentation model (" + std::string(e.what()).substr(0, 120) + ")");
  } catch (const InputError& e) {
    throw InputError(path.string() + ": " + e.what());
  }
}

}  // namespace celkit::segment
