#include <celkit/tween/tween_edits.h>

#include <stdexcept>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/json_io.h>

namespace celkit::tween {
namespace {

Polyline points_of(const nlohmann::json& j) {
  Polyline out;
  for (const auto& p : j) out.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
  return out;
}

cv::Point2d point_of(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

// {"<stroke id>": "bone" | ["bone", ...]}.
std::map<int, std::vector<std::string>> attachments(const nlohmann::json& j, const std::filesystem::path& path) {
  std::map<int, std::vector<std::string>> out;
  for (const auto& [stroke, bones] : j.items()) {
    std::size_t used = 0;
    const int id = std::stoi(stroke, &used);
    if (used != stroke.size()) throw InputError(path.string() + ": attach: \"" + stroke + "\" is not a stroke id");
    out[id] = bones.is_string() ? std::vector<std::string>{bones.get<std::string>()} : bones.get<std::vector<std::string>>();
    if (out[id].empty()) throw InputError(path.string() + ": attach: stroke " + stroke + " names no bone");
  }
  return out;
}

// Kort's fields: groups (a list is key A's, or {"a", "b"}), rules_off, paths, remove_paths.
// `at` names the field being read, for errors.
void read_kort_fields(const nlohmann::json& doc, const std::filesystem::path& path, TweenEdits& e, std::string& at) {
  if (doc.contains("groups")) {
    const nlohmann::json& j = doc.at("groups");
    at = "groups";
    if (j.is_array()) e.groups_a = j.get<std::vector<std::vector<int>>>();
    else if (!j.is_object()) throw InputError(path.string() + ": groups: lists of chain ids, or {\"a\": [...], \"b\": [...]}");
    else {
      if (j.contains("a")) e.groups_a = j.at("a").get<std::vector<std::vector<int>>>();
      if (j.contains("b")) e.groups_b = j.at("b").get<std::vector<std::vector<int>>>();
    }
  }
  if (doc.contains("rules_off")) at = "rules_off", e.rules_off = doc.at("rules_off").get<std::vector<std::string>>();
  if (doc.contains("paths")) {
    at = "paths";
    for (const auto& p : doc.at("paths")) e.paths.push_back(points_of(p));
  }
  if (doc.contains("remove_paths")) at = "remove_paths", e.remove_paths = points_of(doc.at("remove_paths"));
}

}  // namespace

TweenEdits read_tween_edits(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json(path);
  TweenEdits e;
  const auto field = [&](const char* name) -> const nlohmann::json* {
    return doc.contains(name) ? &doc.at(name) : nullptr;
  };
  std::string at;
  try {
    if (const auto* j = field("timing")) at = "timing", e.timing = j->get<std::string>();
    if (const auto* j = field("seeds")) {
      at = "seeds";
      for (const auto& s : *j) e.seeds.emplace_back(s.at(0).get<int>(), s.at(1).get<int>());
    }
    if (const auto* j = field("remove")) {
      at = "remove";
      if (j->contains("a")) e.remove_a = j->at("a").get<std::vector<int>>();
      if (j->contains("b")) e.remove_b = j->at("b").get<std::vector<int>>();
    }
    if (const auto* j = field("lasso")) at = "lasso", e.lasso = points_of(*j);
    if (const auto* j = field("salient_points")) {
      at = "salient_points";
      for (const auto& s : *j) e.salient_points.push_back({point_of(s.at("a")), point_of(s.at("b"))});
    }
    if (const auto* j = field("trajectories")) {
      at = "trajectories";
      for (const auto& t : *j) e.trajectories.push_back(points_of(t));
    }
    if (const auto* j = field("occlusions")) {
      at = "occlusions";
      for (const auto& o : *j) {
        TweenEdits::Occlusion occ;
        const std::string key = o.value("key", "a");
        if (key != "a" && key != "b") throw InputError(path.string() + ": occlusions: \"key\" is \"a\" or \"b\"");
        occ.in_b = key == "b";
        occ.points = points_of(o.at("points"));
        if (occ.points.size() < 2) throw InputError(path.string() + ": occlusions: a stroke needs 2 points or more");
        if (o.contains("visible")) occ.visible = o.at("visible").get<std::vector<bool>>();
        e.occlusions.push_back(std::move(occ));
      }
    }
    if (const auto* j = field("breakdown")) {
      at = "breakdown";
      e.breakdown_t = j->at("t").get<double>();
      if (!(e.breakdown_t > 0 && e.breakdown_t < 1)) throw InputError(path.string() + ": breakdown: t must lie in (0, 1)");
      e.breakdown_key = path.parent_path() / j->at("key").get<std::string>();
    }
    if (const auto* j = field("attach")) at = "attach", e.attach = attachments(*j, path);
    read_kort_fields(doc, path, e, at);
  } catch (const std::invalid_argument&) {
    throw InputError(path.string() + ": attach: a key that is not a stroke id");
  } catch (const std::out_of_range&) {
    throw InputError(path.string() + ": attach: a stroke id out of range");
  } catch (const nlohmann::json::exception& x) {
    throw InputError(path.string() + ": " + at + ": " + x.what());
  }
  return e;
}

}  // namespace celkit::tween
