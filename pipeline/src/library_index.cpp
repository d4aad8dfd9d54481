#include <celkit/pipeline/library_index.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <tbb/parallel_for.h>

#include <celkit/core/error.h>
#include <celkit/core/json_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/stopwatch.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

constexpr const char* kFormat = "celkit-frame-index";
constexpr int kVersion = 1;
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
    if (doc.at("format") != kFormat || doc.at("version") != kVersion || doc.at("settings") != settings ||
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
  write_json(path, {{"format", kFormat}, {"version", kVersion}, {"settings", settings}, {"frames", stamps},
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

LibraryIndex build_index(const CharacterLibrary& library, const LibraryIndexOptions& o) {
  std::vector<int> usable;
  cv::Rect bounds;
  for (std::size_t i = 0; i < library.size(); ++i) {
    if (!library.unusable(i).empty()) continue;
    const int* b = library.frames()[i].bbox;
    bounds = usable.empty() ? cv::Rect(b[0], b[1], b[2], b[3]) : bounds | cv::Rect(b[0], b[1], b[2], b[3]);
    usable.push_back(static_cast<int>(i));
  }
  if (usable.size() < 2)
    throw InputError(library.folder().string() + ": fewer than two usable frames (the others failed or are empty)");
  const resequence::ShapeFrame frame = resequence::shape_frame(bounds, o.side, o.grid);
  std::vector<resequence::SilhouetteShape> shapes(library.size());
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(std::size_t{0}, usable.size(), [&](std::size_t u) {
    shapes[usable[u]] = resequence::silhouette_shape(library.mask(usable[u]), frame);
    o.progress(++done, usable.size() + library.size());
  });
  Progress indexing{[&](std::size_t d, std::size_t) { o.progress(usable.size() + d, usable.size() + library.size()); },
                    o.progress.cancelled};
  const resequence::FrameIndex frame_index = resequence::index_frames(shapes, frame, o.index, indexing);
  LibraryIndex index;
  index.graph = resequence::symmetric_graph(frame_index);
  index.embedding = resequence::isomap_embedding(index.graph, o.isomap);
  index.exact_distances = frame_index.exact_distances;
  index.exact_frames = frame_index.exact_frames;
  index.consecutive = consecutive_distances(library, usable);
  std::vector<double> sorted = index.consecutive;
  const std::size_t at = static_cast<std::size_t>(std::ceil(kThresholdPercentile * sorted.size())) - 1;
  std::nth_element(sorted.begin(), sorted.begin() + at, sorted.end());
  index.default_max_jump = std::max(1.0, sorted[at]);
  return index;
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
  LibraryIndex index = build_index(library, options);
  const OutputLock lock(library.folder());
  write_index(path, index, settings, stamps);
  index.rebuilt = true;
  index.seconds = seconds_since(start);
  return index;
}

}  // namespace celkit::pipeline
