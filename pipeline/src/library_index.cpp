#include <celkit/pipeline/library_index.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <tbb/parallel_for.h>

#include <celkit/core/error.h>
#include <celkit/core/fnv1a.h>
#include <celkit/core/json_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/stopwatch.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

constexpr const char* kIndexFormat = "celkit-frame-index";
constexpr const char* kRowsFormat = "celkit-frame-index-rows";
constexpr int kIndexVersion = 1;
constexpr double kThresholdPercentile = 0.9;

json index_settings(const LibraryIndexOptions& o) {
  return {{"neighbours", o.index.neighbours}, {"max_candidates", o.index.max_candidates},
          {"landmarks", o.isomap.landmarks}, {"side", o.side}, {"grid", o.grid}};
}

// What the index depends on per frame: its mask file as it is now, or why it is not used.
json frame_stamps(const CharacterLibrary& library) {
  json stamps = json::array();
  for (std::size_t i = 0; i < library.size(); ++i) {
    const std::string why = library.unusable(i);
    std::error_code error;
    const fs::path mask = library.mask_path(i);
    const auto bytes = fs::file_size(mask, error);
    if (!why.empty() || error) {
      stamps.push_back({{"stem", library.stem(i)}, {"unusable", why.empty() ? "mask missing" : why}});
      continue;
    }
    stamps.push_back({{"stem", library.stem(i)}, {"mask", library.frames()[i].mask}, {"bytes", bytes},
                      {"mtime_ns", fs::last_write_time(mask).time_since_epoch().count()}});
  }
  return stamps;
}

std::optional<LibraryIndex> read_cached(const fs::path& path, const json& settings, const json& stamps) {
  if (!fs::is_regular_file(path)) return std::nullopt;
  try {
    const json doc = read_json(path);
    if (doc.at("format") != kIndexFormat || doc.at("version") != kIndexVersion || doc.at("settings") != settings ||
        doc.at("frames") != stamps)
      return std::nullopt;
    LibraryIndex index;
    for (const auto& edges : doc.at("neighbours")) {
      index.graph.edges.emplace_back();
      for (const auto& e : edges) index.graph.edges.back().push_back({e.at(0).get<int>(), e.at(1).get<double>()});
    }
    for (const auto& p : doc.at("embedding")) index.embedding.position.push_back({p.at(0), p.at(1)});
    index.embedding.component = doc.at("component").get<std::vector<int>>();
    index.embedding.components = doc.at("components");
    index.consecutive = doc.at("consecutive").get<std::vector<double>>();
    index.default_max_jump = doc.at("default_max_jump");
    index.exact_distances = doc.at("exact_distances");
    index.exact_frames = doc.at("exact_frames");
    const std::size_t n = stamps.size();
    if (index.graph.size() != n || index.embedding.position.size() != n || index.embedding.component.size() != n)
      return std::nullopt;
    for (const auto& edges : index.graph.edges)
      for (const auto& e : edges)
        if (e.frame < 0 || static_cast<std::size_t>(e.frame) >= n || !(e.distance >= 0)) return std::nullopt;
    return index;
  } catch (const std::exception&) {
    return std::nullopt;  // an unreadable cache is rebuilt
  }
}

void write_index(const fs::path& path, const LibraryIndex& index, const json& settings, const json& stamps) {
  json neighbours = json::array(), embedding = json::array();
  for (const auto& edges : index.graph.edges) {
    json list = json::array();
    for (const auto& e : edges) list.push_back({e.frame, std::round(e.distance * 100) / 100});
    neighbours.push_back(list);
  }
  for (const auto& p : index.embedding.position) embedding.push_back({p.x, p.y});
  write_json(path, {{"format", kIndexFormat}, {"version", kIndexVersion}, {"settings", settings}, {"frames", stamps},
                    {"neighbours", neighbours}, {"embedding", embedding}, {"component", index.embedding.component},
                    {"components", index.embedding.components}, {"consecutive", index.consecutive},
                    {"default_max_jump", index.default_max_jump}, {"exact_distances", index.exact_distances},
                    {"exact_frames", index.exact_frames}});
}

// The exact distances between consecutive usable frames, at most kConsecutiveSample of them.
std::vector<double> consecutive_distances(const CharacterLibrary& library, const std::vector<int>& usable) {
  const std::size_t pairs = usable.size() - 1, taken = std::min(pairs, kConsecutiveSample);
  std::vector<double> d(taken);
  tbb::parallel_for(std::size_t{0}, taken, [&](std::size_t s) {
    const std::size_t p = taken == pairs ? s : s * pairs / taken;
    d[s] = hausdorff_distance(library.mask(usable[p]), library.mask(usable[p + 1]));
  });
  return d;
}

struct UsableFrames {
  std::vector<int> frames;  // library frames the index covers
  cv::Rect bounds;          // the union of their boxes
};

UsableFrames usable_frames(const CharacterLibrary& library) {
  UsableFrames u;
  for (std::size_t i = 0; i < library.size(); ++i) {
    if (!library.unusable(i).empty()) continue;
    const int* b = library.frames()[i].bbox;
    const cv::Rect box(b[0], b[1], b[2], b[3]);
    u.bounds = u.frames.empty() ? box : u.bounds | box;
    u.frames.push_back(static_cast<int>(i));
  }
  if (u.frames.size() < 2)
    throw InputError(library.folder().string() + ": fewer than two usable frames (the others failed or are empty)");
  return u;
}

// The neighbours of the frames in `rows`: every usable frame's shape, then the rows' searches.
resequence::FrameIndex index_rows(const CharacterLibrary& library, const UsableFrames& usable,
                                  const LibraryIndexOptions& o, resequence::FrameRows rows) {
  const resequence::ShapeFrame frame = resequence::shape_frame(usable.bounds, o.side, o.grid);
  std::vector<resequence::SilhouetteShape> shapes(library.size());
  const std::size_t n = usable.frames.size(), searched = std::min(rows.end, library.size()) - rows.begin;
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t u) {
    shapes[usable.frames[u]] = resequence::silhouette_shape(library.mask(usable.frames[u]), frame);
    o.progress(++done, n + searched);
  });
  Progress indexing{[&](std::size_t d, std::size_t) { o.progress(n + d, n + searched); }, o.progress.cancelled};
  return resequence::index_frames(shapes, frame, o.index, indexing, rows);
}

// The graph, its embedding and the default threshold, from every frame's neighbours.
LibraryIndex finish_index(const CharacterLibrary& library, const UsableFrames& usable,
                          const resequence::FrameIndex& frame_index, const LibraryIndexOptions& o) {
  LibraryIndex index;
  index.graph = resequence::symmetric_graph(frame_index);
  index.embedding = resequence::isomap_embedding(index.graph, o.isomap);
  index.exact_distances = frame_index.exact_distances;
  index.exact_frames = frame_index.exact_frames;
  index.consecutive = consecutive_distances(library, usable.frames);
  std::vector<double> sorted = index.consecutive;
  const std::size_t at = static_cast<std::size_t>(std::ceil(kThresholdPercentile * sorted.size())) - 1;
  std::nth_element(sorted.begin(), sorted.begin() + at, sorted.end());
  index.default_max_jump = std::max(1.0, sorted[at]);
  return index;
}

// What a shard's rows must match to join an index: the settings and every frame's stamp.
std::string rows_key(const json& settings, const json& stamps) {
  return settings.dump() + "|" + to_hex(fnv1a(stamps.dump()));
}

fs::path rows_path(const CharacterLibrary& library, const Shard& shard) {
  return shard_folder(library.folder(), shard) / "index_rows.json";
}

void write_rows(const fs::path& path, const Shard& shard, const std::string& key, const resequence::FrameIndex& rows,
                std::pair<std::size_t, std::size_t> range) {
  json lists = json::array();
  for (std::size_t i = range.first; i < range.second; ++i) {
    json list = json::array();
    for (const auto& e : rows.neighbours[i]) list.push_back({e.frame, e.distance});
    lists.push_back(list);
  }
  write_json(path, {{"format", kRowsFormat}, {"version", kIndexVersion}, {"shard", {{"index", shard.index}, {"count", shard.count}}},
                    {"key", key}, {"rows", lists}, {"exact_distances", rows.exact_distances},
                    {"exact_frames", rows.exact_frames}});
}

// Every frame's neighbours from a complete set of row shards made with `key`, if there is one.
std::optional<resequence::FrameIndex> rows_from_shards(const CharacterLibrary& library, const std::string& key) {
  std::map<std::size_t, std::map<std::size_t, json>> by_count;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(library.folder() / "shards", ec)) {
    const fs::path path = entry.path() / "index_rows.json";
    if (!fs::is_regular_file(path)) continue;
    try {
      json doc = read_json(path);
      if (doc.at("format") != kRowsFormat || doc.at("version") != kIndexVersion || doc.at("key") != key) continue;
      const std::size_t count = doc.at("shard").at("count").get<std::size_t>();
      const std::size_t index = doc.at("shard").at("index").get<std::size_t>();
      by_count[count][index] = std::move(doc);
    } catch (const std::exception&) {
      // An unreadable or foreign file is not a shard of this index.
    }
  }
  for (const auto& [count, shards] : by_count) {
    if (shards.size() != count) continue;
    resequence::FrameIndex index;
    index.neighbours.resize(library.size());
    bool whole = true;
    for (const auto& [i, doc] : shards) {
      const auto [begin, end] = shard_frames({i, count}, library.size());
      const json& rows = doc.at("rows");
      if (rows.size() != end - begin) whole = false;
      for (std::size_t r = 0; whole && r < rows.size(); ++r)
        for (const auto& e : rows[r]) {
          const int frame = e.at(0).get<int>();
          if (frame < 0 || static_cast<std::size_t>(frame) >= library.size()) whole = false;
          index.neighbours[begin + r].push_back({frame, e.at(1).get<double>()});
        }
      index.exact_distances += doc.at("exact_distances").get<std::size_t>();
      index.exact_frames += doc.at("exact_frames").get<std::size_t>();
    }
    if (whole) return index;
  }
  return std::nullopt;
}

}  // namespace

LibraryIndex library_index(const CharacterLibrary& library, const LibraryIndexOptions& options) {
  const auto start = SteadyClock::now();
  const fs::path path = library.folder() / "index.json";
  const json settings = index_settings(options), stamps = frame_stamps(library);
  if (!options.force)
    if (std::optional<LibraryIndex> cached = read_cached(path, settings, stamps)) {
      cached->seconds = seconds_since(start);
      return *cached;
    }
  const UsableFrames usable = usable_frames(library);
  std::optional<resequence::FrameIndex> rows = rows_from_shards(library, rows_key(settings, stamps));
  const bool from_shards = rows.has_value();
  if (!rows) rows = index_rows(library, usable, options, {});
  LibraryIndex index = finish_index(library, usable, *rows, options);
  index.from_shards = from_shards;
  const OutputLock lock(library.folder());
  write_index(path, index, settings, stamps);
  index.rebuilt = true;
  index.seconds = seconds_since(start);
  return index;
}

}  // namespace celkit::pipeline

namespace celkit::pipeline {

IndexShardSummary index_library_shard(const CharacterLibrary& library, const LibraryIndexOptions& options,
                                      const Shard& shard) {
  const auto start = SteadyClock::now();
  const UsableFrames usable = usable_frames(library);
  const auto range = shard_frames(shard, library.size());
  const OutputLock shared(library.folder(), OutputLock::Mode::Shared);
  const OutputLock alone(shard_folder(library.folder(), shard));
  const resequence::FrameIndex rows = index_rows(library, usable, options, {range.first, range.second});
  write_rows(rows_path(library, shard), shard, rows_key(index_settings(options), frame_stamps(library)), rows, range);
  return {range.second - range.first, rows.exact_distances, seconds_since(start)};
}

}  // namespace celkit::pipeline
