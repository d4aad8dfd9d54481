#pragma once
// The animator's disjoint skeleton of skeletal interpolation (TweenMaker Sec. 3.1; the format in
// README.md): joints are points, bones are line segments between two joints, and bones need not
// connect (a joint that one bone names only is a free end). A joint may carry a path of motion
// from key A to key B, sketched by the animator (Sec. 3.2). One JSON file:
//   {"joints": [{"id": "elbow", "x": 120, "y": 80}, ...],
//    "bones":  [{"id": "forearm", "joints": ["elbow", "wrist"]}, ...],
//    "paths":  {"elbow": [[x, y], ...], ...}}
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>
#include <opencv2/core/types.hpp>

#include <celkit/core/polyline.h>

namespace celkit::tween {

// At most this many joints or bones: a skeleton is a stick figure, not a mesh.
inline constexpr std::size_t kMaxSkeletonElements = 1000;

struct Skeleton {
  struct Joint {
    std::string id;
    cv::Point2d position;
  };
  struct Bone {
    std::string id;
    int from = 0, to = 0;  // indices into joints
  };
  std::vector<Joint> joints;
  std::vector<Bone> bones;
  std::map<int, Polyline> paths;  // joint index -> its sketched path from key A to key B

  int joint_index(const std::string& id) const;  // -1 if none
  int bone_index(const std::string& id) const;   // -1 if none
  cv::Point2d from(const Bone& b) const { return joints[b.from].position; }
  cv::Point2d to(const Bone& b) const { return joints[b.to].position; }
};

// Throws InputError naming the file and the id at fault: a bone naming a missing joint, a bone
// of length 0 (its joints within 0.5 px), a path for an unknown joint or of fewer than 2 points,
// duplicate ids, a coordinate that is not finite or beyond 1e6 px.
Skeleton read_skeleton(const std::filesystem::path& path);

// The same skeleton as read_skeleton takes it (paths included).
nlohmann::json skeleton_json(const Skeleton& skeleton);

// Throws InputError naming `path_b` unless `b` has exactly `a`'s joint and bone ids, each bone
// between the same two joints.
void check_same_rig(const Skeleton& a, const Skeleton& b, const std::filesystem::path& path_b);

}  // namespace celkit::tween
