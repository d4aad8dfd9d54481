#include <celkit/calm/calm_edits.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/json_io.h>

namespace celkit::calm {
namespace {

cv::Point2d point(const nlohmann::json& p, const std::filesystem::path& path, const char* what) {
  if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
    throw InputError(path.string() + ": a pin's \"" + what + "\" must be [x, y]");
  const cv::Point2d out(p[0].get<double>(), p[1].get<double>());
  if (!std::isfinite(out.x) || !std::isfinite(out.y) || std::abs(out.x) > kMaxStrokeCoordinate ||
      std::abs(out.y) > kMaxStrokeCoordinate)
    throw InputError(path.string() + ": a pin's \"" + what + "\" is not a coordinate within 1e6 px");
  return out;
}

}  // namespace

std::vector<FramePin> read_calm_edits(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json(path);
  if (!doc.is_object()) throw InputError(path.string() + ": calm edits must be a JSON object");
  std::vector<FramePin> pins;
  if (!doc.contains("pins")) return pins;
  if (!doc["pins"].is_array()) throw InputError(path.string() + ": \"pins\" must be a list");
  for (const auto& p : doc["pins"]) {
    if (!p.is_object() || !p.contains("from_frame") || !p.contains("to_frame") || !p["from_frame"].is_string() ||
        !p["to_frame"].is_string() || !p.contains("from") || !p.contains("to"))
      throw InputError(path.string() + ": a pin needs \"from_frame\", \"to_frame\", \"from\" and \"to\"");
    pins.push_back({p["from_frame"].get<std::string>(), p["to_frame"].get<std::string>(),
                    {point(p["from"], path, "from"), point(p["to"], path, "to")}});
  }
  return pins;
}

}  // namespace celkit::calm
