#include <celkit/pipeline/inbetween_job.h>

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/atomic_write.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/rgba.h>
#include <celkit/core/stopwatch.h>
#include <celkit/core/timing.h>
#include <celkit/pipeline/output_names.h>
#include <celkit/pipeline/preview.h>
#include <celkit/pipeline/earlier_outputs.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

constexpr double kOnionOpacity = 0.35;

const char* direction_name(registration::TextureDirection d) {
  switch (d) {
    case registration::TextureDirection::AToB: return "A to B (ER1)";
    case registration::TextureDirection::BToA: return "B to A (ER2)";
    case registration::TextureDirection::Blend: return "blend";
    default: return "closer";
  }
}

// Every frame over white at a fixed opacity, key A tinted blue and key B red, in time order.
cv::Mat onion_skin(const cv::Mat& key_a, const cv::Mat& key_b, const std::vector<RasterFrame>& frames) {
  cv::Mat canvas(key_a.size(), CV_32FC3, cv::Scalar::all(1));
  const auto lay = [&](const cv::Mat& image, cv::Vec3f tint) {
    const cv::Mat p = premultiply(straight_rgba(image));
    for (int y = 0; y < canvas.rows; ++y) {
      const cv::Vec4f* s = p.ptr<cv::Vec4f>(y);
      cv::Vec3f* c = canvas.ptr<cv::Vec3f>(y);
      for (int x = 0; x < canvas.cols; ++x) {
        const float a = static_cast<float>(kOnionOpacity) * s[x][3];
        for (int k = 0; k < 3; ++k) c[x][k] = static_cast<float>(kOnionOpacity) * s[x][k] * tint[k] + (1 - a) * c[x][k];
      }
    }
  };
  lay(key_a, {0.45f, 0.6f, 1.0f});
  for (const auto& frame : frames) lay(frame.rgba, {1, 1, 1});
  lay(key_b, {1.0f, 0.5f, 0.45f});
  cv::Mat out;
  canvas.convertTo(out, CV_8U, 255);
  return out;
}

cv::Mat preview_sheet(const cv::Mat& key_a, const cv::Mat& key_b, const std::vector<RasterFrame>& frames) {
  std::vector<SheetTile> tiles{{{over_checkerboard(key_a)}, "key A"}};
  for (const auto& frame : frames) {
    char caption[32];
    std::snprintf(caption, sizeof caption, "t = %.3g", frame.t);
    tiles.push_back({{over_checkerboard(frame.rgba)}, caption});
  }
  tiles.push_back({{over_checkerboard(key_b)}, "key B"});
  tiles.push_back({{onion_skin(key_a, key_b, frames)}, "onion skin"});
  return contact_sheet(tiles);
}

// One registration's record: its rigid motion, steps and distances.
nlohmann::json registration_record(const registration::Registration& g) {
  return {{"rotation_degrees", std::atan2(g.rigid(1, 0), g.rigid(0, 0)) * 180 / CV_PI},
          {"translation", {g.rigid(0, 2), g.rigid(1, 2)}},
          {"steps", g.iterations},
          {"distance_before", g.distance_before},
          {"distance_rigid", g.distance_rigid},
          {"distance_after", g.distance_after}};
}

nlohmann::json registration_records(const std::vector<LayerRegistration>& layers) {
  nlohmann::json records = nlohmann::json::array();
  for (const auto& r : layers) {
    records.push_back({{"id", r.id},
                       {"crop", {r.crop.x, r.crop.y, r.crop.width, r.crop.height}},
                       {"er1", registration_record(r.a_to_b)},
                       {"er2", registration_record(r.b_to_a)},
                       {"seconds", r.seconds}});
  }
  return records;
}

// Per t which texture each layer used, with both Hausdorff distances.
nlohmann::json texture_records(const std::vector<RasterFrame>& frames) {
  nlohmann::json per_t = nlohmann::json::array();
  for (const auto& frame : frames) {
    nlohmann::json layers = nlohmann::json::array();
    for (const auto& l : frame.layers) {
      layers.push_back({{"id", l.id}, {"texture", direction_name(l.used)},
                        {"registration", l.whole_character ? "character" : "layer"},
                        {"hausdorff_er1_px", l.hausdorff_ab}, {"hausdorff_er2_px", l.hausdorff_ba}});
    }
    per_t.push_back({{"t", frame.t}, {"layers", layers}});
  }
  return per_t;
}

}  // namespace

InbetweenJobSummary run_inbetween_job(const InbetweenJobOptions& o) {
  const LayerKeys keys = read_layer_keys(o.keys);
  const cv::Mat &key_a = keys.key_a, &key_b = keys.key_b;
  InbetweenJobSummary summary;
  summary.ts = parse_timing(o.timing);
  const auto fit_start = SteadyClock::now();
  const RasterInbetween inbetween(key_a, key_b, keys.layers_a, keys.layers_b, o.inbetween, keys.edits, o.progress);
  summary.fit_seconds = seconds_since(fit_start);
  summary.layers = inbetween.registrations().size();

  const auto render_start = SteadyClock::now();
  std::vector<RasterFrame> frames;
  for (double t : summary.ts) frames.push_back(inbetween.at(t));
  summary.render_seconds = seconds_since(render_start);

  const OutputLock lock(o.output);
  const EarlierOutputs earlier(o.output);
  OutputBatch batch;  // a run that fails part-way leaves the earlier run's files as they were
  const std::string ext = key_a.depth() == CV_32F ? "exr" : "png";
  nlohmann::json outputs = nlohmann::json::array();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    write_image(batch.stage(o.output / numbered("inbetween", i, ext)), frames[i].rgba);
    outputs.push_back({{"path", numbered("inbetween", i, ext)}, {"kind", "inbetween"}, {"t", frames[i].t}});
  }
  summary.preview = o.output / "preview.png";
  write_image(batch.stage(summary.preview), preview_sheet(key_a, key_b, frames));
  outputs.push_back({{"path", "preview.png"}, {"kind", "preview"}});

  const auto& e = o.inbetween.elastic;
  nlohmann::json manifest = layer_job_record(o, summary.ts);
  manifest.update({{"format", "celkit-inbetween-run"},
                   {"elastic", {{"mu", e.mu}, {"lambda", e.lambda}, {"data_weight", e.data_weight}}},
                   {"texture", direction_name(o.inbetween.direction)},
                   {"keep_still", o.inbetween.keep_still},
                   {"fit_seconds", summary.fit_seconds}, {"render_seconds", summary.render_seconds},
                   {"registrations", registration_records(inbetween.registrations())},
                   {"frames", texture_records(frames)}, {"outputs", outputs}});
  write_json(batch.stage(o.output / "manifest.json"), manifest);
  batch.commit();
  earlier.remove_unlisted(outputs);
  return summary;
}

}  // namespace celkit::pipeline
