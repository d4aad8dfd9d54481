#include <celkit/contour/layer_edits.h>

#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/json_io.h>

namespace celkit::contour {
namespace {

cv::Point2d point(const nlohmann::json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
    throw InputError(where + " is not a point [x, y]");
  }
  const cv::Point2d p(value[0].get<double>(), value[1].get<double>());
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InputError(where + " is not finite");
  return p;
}

}  // namespace

std::map<int, LayerEdits> read_layer_edits(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json(path);
  std::map<int, LayerEdits> edits;
  if (!doc.is_object()) throw InputError(path.string() + ": expected an object");
  if (!doc.contains("layers")) return edits;
  if (!doc["layers"].is_object()) throw InputError(path.string() + ": \"layers\" must be an object of layer ids");
  for (const auto& [key, layer] : doc["layers"].items()) {
    const std::string where = path.string() + ": layers." + key;
    int id = 0;
    const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), id);
    if (ec != std::errc() || end != key.data() + key.size() || id <= 0) throw InputError(where + " is not a layer id");
    LayerEdits& e = edits[id];
    if (layer.contains("icp_pairs")) {
      const auto& pairs = layer["icp_pairs"];
      if (!pairs.is_array() || pairs.size() < 2) throw InputError(where + ".icp_pairs needs at least 2 pairs");
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        const std::string at = where + ".icp_pairs[" + std::to_string(i) + "]";
        if (!pairs[i].is_array() || pairs[i].size() != 2) throw InputError(at + " is not a pair [[xa, ya], [xb, yb]]");
        e.pairs_a.push_back(point(pairs[i][0], at));
        e.pairs_b.push_back(point(pairs[i][1], at));
      }
    }
    if (layer.contains("constraints")) {
      const auto& constraints = layer["constraints"];
      if (!constraints.is_array()) throw InputError(where + ".constraints must be a list");
      for (std::size_t i = 0; i < constraints.size(); ++i) {
        const std::string at = where + ".constraints[" + std::to_string(i) + "]";
        const auto& c = constraints[i];
        if (!c.is_object() || !c.contains("t") || !c["t"].is_number() || !c.contains("point")) {
          throw InputError(at + " needs \"t\" and \"point\"");
        }
        const double t = c["t"].get<double>();
        if (!(t > 0 && t < 1)) throw InputError(at + ".t must lie strictly between 0 and 1");
        e.constraints.push_back({point(c["point"], at + ".point"), t});
      }
    }
  }
  return edits;
}

}  // namespace celkit::contour
