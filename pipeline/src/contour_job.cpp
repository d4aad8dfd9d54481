#include <celkit/pipeline/contour_job.h>

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/contour/character_inbetween.h>
#include <celkit/core/atomic_write.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/stopwatch.h>
#include <celkit/core/timing.h>
#include <celkit/pipeline/layer_preview.h>
#include <celkit/pipeline/output_names.h>
#include <celkit/pipeline/preview.h>
#include <celkit/pipeline/earlier_outputs.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

std::string hex(cv::Scalar c) {
  char s[8];
  std::snprintf(s, sizeof s, "#%02x%02x%02x", static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2]));
  return s;
}

nlohmann::json polygons_json(const std::vector<contour::Polygon>& polygons) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& polygon : polygons) {
    nlohmann::json p = nlohmann::json::array();
    for (const auto& q : polygon) p.push_back({std::round(q.x * 1000) / 1000, std::round(q.y * 1000) / 1000});
    out.push_back(std::move(p));
  }
  return out;
}

std::string frame_svg(const contour::CharacterFrame& frame, const std::vector<contour::LayerInfo>& layers, cv::Size size) {
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size.width << "\" height=\"" << size.height
      << "\" viewBox=\"-0.5 -0.5 " << size.width << " " << size.height << "\">\n";
  svg << "<title>celkit contour inbetween, t = " << frame.t << "</title>\n";
  for (std::size_t i = 0; i < frame.layers.size(); ++i) {
    const auto& [id, slice] = frame.layers[i];
    const std::string colour = hex(layer_colour(id));
    svg << "<path id=\"layer-" << id << "\" data-name=\"" << layers[i].name << "\" fill=\"" << colour
        << "\" fill-opacity=\"0.6\" fill-rule=\"evenodd\" stroke=\"" << colour << "\" stroke-width=\"1\" d=\"";
    svg.precision(6);
    for (const auto& polygon : slice.polygons) {
      for (std::size_t k = 0; k < polygon.size(); ++k) svg << (k ? " L" : "M") << polygon[k].x << " " << polygon[k].y;
      svg << " Z ";
    }
    svg << "\"/>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

// The picture to look at: key A, every inbetween, key B (each layer in its colour with its
// outline), then an onion skin with the keys filled faintly and every contour drawn in a colour
// running from key A's blue to key B's red.
cv::Mat overlay_sheet(const cv::Mat& key_a, const cv::Mat& key_b, const std::vector<contour::CharacterFrame>& frames,
                      const contour::CharacterInbetween& character) {
  const contour::CharacterFrame at_a = character.at(0.0), at_b = character.at(1.0);
  const cv::Scalar blue(40, 90, 220), red(220, 50, 40);
  std::vector<SheetTile> tiles;
  const auto key_tile = [&](const cv::Mat& key, const contour::CharacterFrame& frame, const char* caption) {
    cv::Mat picture = over_checkerboard(key);
    for (const auto& [id, slice] : frame.layers) draw_polylines(picture, slice.polygons, layer_colour(id), 2);
    tiles.push_back({{picture}, caption});
  };
  key_tile(key_a, at_a, "key A");
  for (const auto& frame : frames) {
    cv::Mat picture = colour_labels(frame.labels);
    for (const auto& [id, slice] : frame.layers) draw_polylines(picture, slice.polygons, {30, 30, 30}, 1);
    char caption[32];
    std::snprintf(caption, sizeof caption, "t = %.3g", frame.t);
    tiles.push_back({{picture}, caption});
  }
  key_tile(key_b, at_b, "key B");

  cv::Mat onion(key_a.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  for (const auto* key : {&at_a, &at_b}) {
    cv::Mat fill(onion.size(), CV_8UC3, key == &at_a ? blue : red);
    cv::addWeighted(onion, 0.8, fill, 0.2, 0, fill);
    fill.copyTo(onion, key->labels != 0);
  }
  for (const auto* key : {&at_a, &at_b})
    for (const auto& [id, slice] : key->layers) draw_polylines(onion, slice.polygons, key == &at_a ? blue : red, 1);
  for (const auto& frame : frames) {
    const cv::Scalar colour = (1 - frame.t) * blue + frame.t * red;
    for (const auto& [id, slice] : frame.layers) draw_polylines(onion, slice.polygons, colour, 1);
  }
  tiles.push_back({{onion}, "onion skin"});
  return contact_sheet(tiles);
}

// Per t the label image, the contours as JSON and as SVG; returns the outputs' records.
nlohmann::json write_frames(OutputBatch& batch, const fs::path& output, const std::vector<contour::CharacterFrame>& frames,
                            const std::vector<contour::LayerInfo>& infos) {
  nlohmann::json outputs = nlohmann::json::array();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& frame = frames[i];
    write_image(batch.stage(output / numbered("labels", i, "png")), frame.labels);
    nlohmann::json layers = nlohmann::json::array();
    for (std::size_t k = 0; k < frame.layers.size(); ++k) {
      const auto& [id, slice] = frame.layers[k];
      layers.push_back({{"id", id},
                        {"name", infos[k].name},
                        {"scale", slice.scale},
                        {"area", cv::countNonZero(slice.mask)},
                        {"polygons", polygons_json(slice.polygons)}});
    }
    write_json(batch.stage(output / numbered("contours", i, "json")),
               {{"format", "celkit-contours"}, {"t", frame.t}, {"width", frame.labels.cols},
                {"height", frame.labels.rows}, {"layers", layers}});
    write_text_atomically(batch.stage(output / numbered("contours", i, "svg")),
                          frame_svg(frame, infos, frame.labels.size()));
    outputs.push_back({{"path", numbered("labels", i, "png")}, {"kind", "labels"}, {"t", frame.t}});
    outputs.push_back({{"path", numbered("contours", i, "json")}, {"kind", "contours"}, {"t", frame.t}});
    outputs.push_back({{"path", numbered("contours", i, "svg")}, {"kind", "contours svg"}, {"t", frame.t}});
  }
  return outputs;
}

// Each layer's fit: its alignment, key spacing, samples, tiles and mesh.
nlohmann::json fit_records(const contour::CharacterInbetween& character) {
  nlohmann::json fits = nlohmann::json::array();
  for (std::size_t k = 0; k < character.layers().size(); ++k) {
    const auto& layer = character.layer(k);
    const auto& motion = layer.surface().motion;
    fits.push_back({{"id", character.layers()[k].id},
                    {"name", character.layers()[k].name},
                    {"rotation_degrees", motion.angle * 180 / CV_PI},
                    {"translation", {motion.shift.x, motion.shift.y}},
                    {"key_spacing", layer.surface().key_spacing},
                    {"samples", layer.surface().samples.size()},
                    {"tiles", layer.surface().surface->tile_count()},
                    {"triangles", layer.mesh().slab.mesh.triangles.size()},
                    {"band_pixels_clamped", layer.mesh().slab.clamped_rim_pixels}});
  }
  return fits;
}

}  // namespace

ContourJobSummary run_contour_job(const ContourJobOptions& o) {
  const LayerKeys keys = read_layer_keys(o.keys);
  ContourJobSummary summary;
  summary.ts = parse_timing(o.timing);
  const auto fit_start = SteadyClock::now();
  const contour::CharacterInbetween character(keys.layers_a, keys.layers_b, o.contour, keys.edits, o.progress);
  summary.fit_seconds = seconds_since(fit_start);
  summary.layers = character.layers().size();

  const auto slice_start = SteadyClock::now();
  std::vector<contour::CharacterFrame> frames;
  for (double t : summary.ts) frames.push_back(character.at(t));
  summary.slice_seconds = seconds_since(slice_start);

  const OutputLock lock(o.output);
  const EarlierOutputs earlier(o.output);
  OutputBatch batch;  // a run that fails part-way leaves the earlier run's files as they were
  nlohmann::json outputs = write_frames(batch, o.output, frames, character.layers());
  summary.overlay = o.output / "overlay.png";
  write_image(batch.stage(summary.overlay), overlay_sheet(keys.key_a, keys.key_b, frames, character));
  outputs.push_back({{"path", "overlay.png"}, {"kind", "preview"}});

  nlohmann::json manifest = layer_job_record(o, summary.ts);
  manifest.update({{"format", "celkit-contour-run"},
                   {"fit_seconds", summary.fit_seconds}, {"slice_seconds", summary.slice_seconds},
                   {"layers", fit_records(character)}, {"outputs", outputs}});
  write_json(batch.stage(o.output / "manifest.json"), manifest);
  batch.commit();
  earlier.remove_unlisted(outputs);
  return summary;
}

}  // namespace celkit::pipeline
