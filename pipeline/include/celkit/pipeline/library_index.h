#pragma once
// The frame index of a character library, cached in the library (`celkit library index LIB`,
// and on demand by its consumers): per frame its nearest frames by silhouette Hausdorff distance
// (resequence/frame_index.h), the neighbour graph, its Isomap embedding, and the distances
// between consecutive frames that set the default jump threshold.
//
// LIB/index.json (README "File formats") records each frame's mask by path, size and
// modification time and the index settings; it is rebuilt when any of them changes.
//
// The default threshold: the 90th percentile of the exact distances between consecutive usable
// frames of the library as built (the steps its own animation takes; a tenth of the artist's
// steps may be larger, such as fast action and cuts). At most kConsecutiveSample pairs, spread
// evenly, are measured.
#include <filesystem>
#include <vector>

#include <celkit/core/progress.h>
#include <celkit/pipeline/character_library.h>
#include <celkit/pipeline/library_shards.h>
#include <celkit/resequence/frame_index.h>
#include <celkit/resequence/isomap_embedding.h>
#include <celkit/resequence/neighbour_graph.h>

namespace celkit::pipeline {

inline constexpr std::size_t kConsecutiveSample = 300;

struct LibraryIndexOptions {
  resequence::IndexOptions index;
  resequence::IsomapOptions isomap;
  int side = 256;        // the shapes' longer side, px (silhouette_shape.h)
  int grid = 24;         // the lower bound's grid
  bool force = false;    // rebuild even if the cache is current
  Progress progress;     // one unit per frame shaped, then per frame indexed
};

struct LibraryIndex {
  resequence::NeighbourGraph graph;    // over every library frame; unusable ones have no edges
  resequence::Embedding embedding;
  std::vector<double> consecutive;     // exact, frame px, between the sampled consecutive pairs
  double default_max_jump = 0;         // frame px
  std::size_t exact_distances = 0, exact_frames = 0;
  bool rebuilt = false;                // false: read from the cache
  bool from_shards = false;            // rebuilt from row shards (index_library_shard)
  double seconds = 0;
};

// Reads LIB/index.json if current, else builds and writes it. Throws InputError as
// CharacterLibrary does, or if fewer than two frames are usable.
//
// To rebuild it, every frame's neighbours come from a complete set of row shards made for this
// library as it is now with these settings, if there is one; else they are searched here.
LibraryIndex library_index(const CharacterLibrary& library, const LibraryIndexOptions& options = {});

// Archive scale: the neighbours of one shard's run of frames (library_shards.h) among all frames,
// into LIB/shards/IIII-of-NNNN/index_rows.json, with the settings and a fingerprint of every
// frame's stamp. Shards run side by side; `library_index` then joins them instead of searching.
// The rows are those the whole search finds, so the index is the same either way.
struct IndexShardSummary {
  std::size_t frames = 0, exact_distances = 0;
  double seconds = 0;
};
IndexShardSummary index_library_shard(const CharacterLibrary& library, const LibraryIndexOptions& options,
                                      const Shard& shard);

}  // namespace celkit::pipeline
