#pragma once
// The frame index of a character library (de Juan & Bodenheimer Sec. 1, 4; their [dJB04]):
// every frame's nearest frames by the Hausdorff distance between silhouettes, the k-nearest-
// neighbour graph that Isomap embeds and that re-sequenced paths walk.
//
// Exact distances cost an outline's length each, so they are taken only where they can matter.
// Every pair gets the cheap lower bound of silhouette_shape.h (grid^2 byte differences); each
// frame then takes exact distances in the order of its bounds and stops when the next bound
// cannot beat its k-th exact distance (the neighbours are then exact) or after
// `max_candidates` exact distances (then they are the best of those). Time: O(N^2 grid^2) for
// the bounds, O(N max_candidates outline) for the exact distances; memory O(N region).
#include <cstddef>
#include <vector>

#include <celkit/core/progress.h>
#include <celkit/resequence/silhouette_shape.h>

namespace celkit::resequence {

struct IndexOptions {
  int neighbours = 10;       // k: the neighbours kept per frame
  int max_candidates = 80;   // exact distances per frame at most (>= neighbours)
};

struct Neighbour {
  int frame = 0;
  double distance = 0;       // frame pixels
};

struct FrameIndex {
  std::vector<std::vector<Neighbour>> neighbours;  // per frame, nearest first; empty shapes have none
  std::size_t exact_distances = 0;  // exact distances taken
  std::size_t exact_frames = 0;     // frames whose neighbours the bounds proved exact
};

// The frames whose neighbours are found: [begin, end), clipped to the shapes. Each frame's
// neighbours depend on nothing but the shapes, so rows found apart (the shards of `celkit
// library index --shard`) are the rows found together.
struct FrameRows {
  std::size_t begin = 0, end = static_cast<std::size_t>(-1);
};

// Indexes shapes made in one ShapeFrame: the neighbours of the frames in `rows` among all frames
// (the other frames' lists stay empty). Empty shapes (failed or empty frames) are nobody's
// neighbour. Progress: one unit per frame of `rows`.
FrameIndex index_frames(const std::vector<SilhouetteShape>& shapes, const ShapeFrame& frame,
                        const IndexOptions& options = {}, const Progress& progress = {}, FrameRows rows = {});

}  // namespace celkit::resequence
