#include <celkit/tween/skeleton.h>

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/core/json_io.h>
#include <celkit/core/stroke_graph.h>

namespace celkit::tween {
namespace {

constexpr double kShortestBone = 0.5;  // px

cv::Point2d checked_point(double x, double y, const std::string& where) {
  if (!std::isfinite(x) || !std::isfinite(y) || std::abs(x) > kMaxStrokeCoordinate || std::abs(y) > kMaxStrokeCoordinate) {
    throw InputError(where + ": a coordinate that is not finite or beyond 1e6 px");
  }
  return {x, y};
}

void check_count(const nlohmann::json& list, const std::string& where) {
  if (!list.is_array() && !list.is_object()) throw InputError(where + " must be a list");
  if (list.size() > kMaxSkeletonElements) {
    throw InputError(where + ": " + std::to_string(list.size()) + " entries, more than the " +
                     std::to_string(kMaxSkeletonElements) + " a skeleton may have");
  }
}

Skeleton parse_skeleton(const nlohmann::json& doc, const std::string& file) {
  Skeleton s;
  check_count(doc.at("joints"), file + ": joints");
  for (const auto& j : doc.at("joints")) {
    const std::string id = j.at("id").get<std::string>();
    if (s.joint_index(id) >= 0) throw InputError(file + ": joint \"" + id + "\" is given twice");
    s.joints.push_back({id, checked_point(j.at("x").get<double>(), j.at("y").get<double>(), file + ": joint \"" + id + "\"")});
  }
  check_count(doc.at("bones"), file + ": bones");
  for (const auto& b : doc.at("bones")) {
    const std::string id = b.at("id").get<std::string>();
    const std::string where = file + ": bone \"" + id + "\"";
    if (s.bone_index(id) >= 0) throw InputError(where + " is given twice");
    const auto& ends = b.at("joints");
    if (!ends.is_array() || ends.size() != 2) throw InputError(where + ": \"joints\" names two joints");
    Skeleton::Bone bone{id, s.joint_index(ends.at(0).get<std::string>()), s.joint_index(ends.at(1).get<std::string>())};
    for (int k = 0; k < 2; ++k) {
      if ((k ? bone.to : bone.from) < 0) throw InputError(where + " names the missing joint \"" + ends.at(k).get<std::string>() + "\"");
    }
    if (cv::norm(s.from(bone) - s.to(bone)) < kShortestBone) throw InputError(where + " has length 0 (its joints coincide)");
    s.bones.push_back(bone);
  }
  if (doc.contains("paths")) {
    check_count(doc.at("paths"), file + ": paths");
    for (const auto& [id, points] : doc.at("paths").items()) {
      const int joint = s.joint_index(id);
      if (joint < 0) throw InputError(file + ": a path for the unknown joint \"" + id + "\"");
      Polyline path;
      for (const auto& p : points) path.push_back(checked_point(p.at(0).get<double>(), p.at(1).get<double>(), file + ": path of \"" + id + "\""));
      if (path.size() < 2) throw InputError(file + ": the path of \"" + id + "\" needs 2 points or more");
      s.paths[joint] = std::move(path);
    }
  }
  return s;
}

}  // namespace

int Skeleton::joint_index(const std::string& id) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].id == id) return static_cast<int>(i);
  return -1;
}

int Skeleton::bone_index(const std::string& id) const {
  for (std::size_t i = 0; i < bones.size(); ++i)
    if (bones[i].id == id) return static_cast<int>(i);
  return -1;
}

Skeleton read_skeleton(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json(path);
  try {
    if (!doc.is_object()) throw InputError(path.string() + ": a skeleton is a JSON object with \"joints\" and \"bones\"");
    return parse_skeleton(doc, path.string());
  } catch (const nlohmann::json::exception& x) {
    throw InputError(path.string() + ": not a skeleton (" + x.what() + ")");
  }
}

nlohmann::json skeleton_json(const Skeleton& s) {
  nlohmann::json doc = {{"joints", nlohmann::json::array()}, {"bones", nlohmann::json::array()}};
  for (const auto& j : s.joints) doc["joints"].push_back({{"id", j.id}, {"x", j.position.x}, {"y", j.position.y}});
  for (const auto& b : s.bones) doc["bones"].push_back({{"id", b.id}, {"joints", {s.joints[b.from].id, s.joints[b.to].id}}});
  for (const auto& [joint, path] : s.paths) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : path) points.push_back({p.x, p.y});
    doc["paths"][s.joints[joint].id] = points;
  }
  return doc;
}

void check_same_rig(const Skeleton& a, const Skeleton& b, const std::filesystem::path& path_b) {
  const auto differ = [&](const std::string& what) {
    throw InputError(path_b.string() + ": " + what + " (key B's skeleton must have key A's joints and bones)");
  };
  for (const auto& j : b.joints)
    if (a.joint_index(j.id) < 0) differ("joint \"" + j.id + "\" is not in key A's skeleton");
  for (const auto& j : a.joints)
    if (b.joint_index(j.id) < 0) differ("joint \"" + j.id + "\" of key A's skeleton is missing");
  for (const auto& bone : b.bones)
    if (a.bone_index(bone.id) < 0) differ("bone \"" + bone.id + "\" is not in key A's skeleton");
  for (const auto& bone : a.bones) {
    const int k = b.bone_index(bone.id);
    if (k < 0) differ("bone \"" + bone.id + "\" of key A's skeleton is missing");
    if (b.joints[b.bones[k].from].id != a.joints[bone.from].id || b.joints[b.bones[k].to].id != a.joints[bone.to].id) {
      differ("bone \"" + bone.id + "\" joins other joints than in key A's skeleton");
    }
  }
}

}  // namespace celkit::tween
