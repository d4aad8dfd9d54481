#pragma once
// OUT/map.png of `celkit resequence`: the library's Isomap embedding with every frame a dot
// (grey; unusable frames hollow), the walk drawn over it from its start (green) through its
// waypoints (blue) to its end (red), each stop named, and each jump above the threshold marked: orange and "+n" when filled with n
// inbetweens, red and "!" when it could not be.
#include <vector>

#include <opencv2/core/mat.hpp>

#include <celkit/pipeline/character_library.h>
#include <celkit/resequence/isomap_embedding.h>

namespace celkit::pipeline {

struct MapJump {
  int a = 0, b = 0;    // library frames
  int inbetweens = 0;
  bool filled = true;
};

// 8-bit RGB. `walk`: the library frames of the clip in order; `stops`: start, waypoints, end.
cv::Mat sequence_map(const CharacterLibrary& library, const resequence::Embedding& embedding,
                     const std::vector<int>& walk, const std::vector<int>& stops, const std::vector<MapJump>& jumps);

}  // namespace celkit::pipeline
