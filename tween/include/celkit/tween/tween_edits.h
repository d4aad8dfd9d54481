#pragma once
// User guidance for `celkit tween` (BetweenIT Sec. 4; the edits format in README.md), one JSON file:
//   {"timing": "even:3",                                   a timing chart (the command's --timing wins)
//    "seeds": [[a, b], ...],                                correspondence seeds: stroke ids in A, B
//    "remove": {"a": [ids], "b": [ids]},                    strokes never to be matched
//    "lasso": [[x, y], ...],                                match only inside this polygon
//    "salient_points": [{"a": [x, y], "b": [x, y]}],        split the nearest stroke of each key there
//    "trajectories": [[[x, y], ...], ...],                  a path for the node nearest its first point
//    "occlusions": [{"key": "a", "points": [[x, y], ...],   a stroke drawn through an occlusion,
//                    "visible": [false, true, ...]}],       split where it crosses the drawing
//    "breakdown": {"t": 0.5, "key": "file"},               a breakdown key (path relative to this file)
//    "attach": {"12": "forearm", "13": ["arm", "hand"]},   skeletal: the bones a stroke of A attaches to
//    "groups": {"a": [[ids]], "b": [[ids]]},               Kort: user groups of chain ids per key
//                                                           (a plain list: key A's)
//    "rules_off": ["layering", ...],                        Kort: rules switched off by name
//    "paths": [[[x, y], ...], ...],                         Kort: a drawn animation path, from key A's
//                                                           chain nearest its first point to key
//                                                           B's nearest its last
//    "remove_paths": [[x, y], ...]}                         Kort: remove the path nearest each point
// Every field is optional. Stroke ids are the keys' own (before any split); chain ids are the
// ones `celkit tween --matcher kort` writes in its manifest.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/core/polyline.h>

namespace celkit::tween {

struct TweenEdits {
  std::string timing;
  std::vector<std::pair<int, int>> seeds;
  std::vector<int> remove_a, remove_b;
  Polyline lasso;
  struct SalientPair {
    cv::Point2d a, b;
  };
  std::vector<SalientPair> salient_points;
  std::vector<Polyline> trajectories;
  struct Occlusion {
    bool in_b = false;           // drawn on key B (else key A)
    Polyline points;
    std::vector<bool> visible;   // per substroke; missing entries alternate, the first hidden
  };
  std::vector<Occlusion> occlusions;
  double breakdown_t = 0;
  std::filesystem::path breakdown_key;  // empty: none
  std::map<int, std::vector<std::string>> attach;  // key A stroke id -> bone ids (skeletal interpolation)
  // Kort's matcher (kort/): groups of chain ids, rules off, drawn and removed animation paths.
  std::vector<std::vector<int>> groups_a, groups_b;
  std::vector<std::string> rules_off;
  std::vector<Polyline> paths;
  Polyline remove_paths;
};

// Throws InputError naming the file and the field at fault.
TweenEdits read_tween_edits(const std::filesystem::path& path);

}  // namespace celkit::tween
