#include <celkit/pipeline/library_manifest.h>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/json_io.h>

namespace celkit::pipeline {

constexpr const char* kFormat = "celkit-library-manifest";
constexpr int kVersion = 1;

nlohmann::json to_json(const FrameRecord& r) {
  nlohmann::json doc = {
      {"input", r.input},
      {"input_bytes", r.input_bytes},
      {"input_mtime_ns", r.input_mtime},
      {"flags", r.flags},
  };
  if (r.failed()) {
    doc["error"] = r.error;
    return doc;
  }
  doc.update({{"mask", r.mask},
              {"cutout", r.cutout},
              {"width", r.width},
              {"height", r.height},
              {"area", r.area},
              {"bbox", {r.bbox[0], r.bbox[1], r.bbox[2], r.bbox[3]}},
              {"centroid", {r.centroid[0], r.centroid[1]}},
              {"regions_found", r.regions_found},
              {"regions_dropped", r.regions_dropped},
              {"dropped_area", r.dropped_area},
              {"largest_dropped_area", r.largest_dropped_area},
              {"holes_filled", r.holes_filled},
              {"filled_area", r.filled_area},
              {"holes_kept", r.holes_kept},
              {"closed_area", r.closed_area},
              {"confidence", r.confidence},
              {"method", r.method}});
  return doc;
}

FrameRecord frame_record_from_json(const nlohmann::json& doc) {
  FrameRecord r;
  r.input = doc.at("input").get<std::string>();
  r.input_bytes = doc.at("input_bytes").get<std::uintmax_t>();
  r.input_mtime = doc.at("input_mtime_ns").get<std::int64_t>();
  r.flags = doc.at("flags").get<std::vector<std::string>>();
  if (doc.contains("error")) {
    r.error = doc.at("error").get<std::string>();
    return r;
  }
  r.mask = doc.at("mask").get<std::string>();
  r.cutout = doc.at("cutout").get<std::string>();
  r.width = doc.at("width").get<int>();
  r.height = doc.at("height").get<int>();
  r.area = doc.at("area").get<long>();
  for (int i = 0; i < 4; ++i) r.bbox[i] = doc.at("bbox").at(i).get<int>();
  for (int i = 0; i < 2; ++i) r.centroid[i] = doc.at("centroid").at(i).get<double>();
  r.regions_found = doc.at("regions_found").get<int>();
  r.regions_dropped = doc.at("regions_dropped").get<int>();
  r.dropped_area = doc.at("dropped_area").get<long>();
  r.largest_dropped_area = doc.at("largest_dropped_area").get<long>();
  r.holes_filled = doc.at("holes_filled").get<int>();
  r.filled_area = doc.at("filled_area").get<long>();
  r.holes_kept = doc.at("holes_kept").get<int>();
  r.closed_area = doc.value("closed_area", 0L);  // absent in manifests written before line-art
  r.confidence = doc.value("confidence", 1.0);
  r.method = doc.value("method", "");
  return r;
}

void write_manifest(const std::filesystem::path& outdir, const LibraryManifest& manifest,
                    const std::vector<std::string>& extra_outputs) {
  nlohmann::json frames = nlohmann::json::array(), outputs = nlohmann::json::array();
  for (const FrameRecord& r : manifest.frames) {
    frames.push_back(to_json(r));
    if (!r.failed()) {
      outputs.push_back({{"path", r.mask}, {"kind", "mask"}});
      outputs.push_back({{"path", r.cutout}, {"kind", "cutout"}});
    }
  }
  for (const std::string& path : extra_outputs) outputs.push_back({{"path", path}, {"kind", "preview"}});
  const nlohmann::json doc = {{"format", kFormat},
                              {"version", kVersion},
                              {"settings", nlohmann::json::parse(manifest.settings)},
                              {"frames", frames},
                              {"outputs", outputs}};
  write_json(outdir / "manifest.json", doc);
}

std::optional<LibraryManifest> read_manifest(const std::filesystem::path& outdir) {
  const std::filesystem::path path = outdir / "manifest.json";
  if (!std::filesystem::exists(path)) return std::nullopt;
  const nlohmann::json doc = read_json(path);
  try {
    if (doc.value("format", "") != kFormat) throw InputError(path.string() + ": not a celkit library manifest");
    if (doc.value("version", 0) != kVersion)
      throw InputError(path.string() + ": a library of manifest version " + doc.value("version", nlohmann::json(0)).dump() +
                       "; this celkit reads version " + std::to_string(kVersion) + " (rebuild it with --force)");
    LibraryManifest manifest;
    manifest.settings = doc.at("settings").dump();
    for (const auto& frame : doc.at("frames")) manifest.frames.push_back(frame_record_from_json(frame));
    return manifest;
  } catch (const nlohmann::json::exception&) {
    throw InputError(path.string() + ": malformed library manifest (pass --force to rebuild)");
  }
}

}  // namespace celkit::pipeline
