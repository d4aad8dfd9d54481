#include <celkit/pipeline/earlier_outputs.h>

#include <fstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

// The relative paths of an "outputs" array that stay inside the folder.
std::set<fs::path> inside_paths(const nlohmann::json& outputs) {
  std::set<fs::path> out;
  if (!outputs.is_array()) return out;
  for (const auto& o : outputs) {
    if (!o.is_object() || !o.contains("path") || !o["path"].is_string()) continue;
    const fs::path p = fs::path(o["path"].get<std::string>()).lexically_normal();
    if (p.empty() || p.is_absolute() || *p.begin() == "..") continue;
    out.insert(p);
  }
  return out;
}

}  // namespace

EarlierOutputs::EarlierOutputs(const fs::path& dir) : dir_(dir) {
  std::ifstream in(dir / "manifest.json");
  if (!in) return;
  const nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
  if (manifest.is_object() && manifest.contains("outputs")) listed_ = inside_paths(manifest["outputs"]);
}

void EarlierOutputs::remove_unlisted(const nlohmann::json& outputs) const {
  const std::set<fs::path> now = inside_paths(outputs);
  for (const fs::path& p : listed_) {
    if (now.count(p) || p == "manifest.json") continue;
    std::error_code error;
    const fs::path path = dir_ / p;
    if (!fs::is_regular_file(path, error)) continue;
    if (!fs::remove(path, error) && error)
      throw InputError(path.string() + ": an earlier run's output that cannot be removed (" + error.message() + ")");
    // Folders the earlier run made and this one left empty go too (never the output folder).
    for (fs::path parent = p.parent_path(); !parent.empty(); parent = parent.parent_path())
      if (!fs::remove(dir_ / parent, error)) break;  // fails on a folder that is not empty
  }
}

}  // namespace celkit::pipeline
