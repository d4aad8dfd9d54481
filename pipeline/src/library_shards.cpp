#include <celkit/pipeline/library_shards.h>

#include <charconv>
#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/fnv1a.h>
#include <celkit/core/json_io.h>
#include <celkit/core/output_lock.h>
#include <celkit/pipeline/library_sequence.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

constexpr const char* kShardFormat = "celkit-library-shard";
constexpr int kShardVersion = 1;

std::optional<std::size_t> parse_count(std::string_view text) {
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

ShardRecord shard_record_from_json(const nlohmann::json& doc) {
  ShardRecord r;
  const nlohmann::json& shard = doc.at("shard");
  r.shard = {shard.at("index").get<std::size_t>(), shard.at("count").get<std::size_t>()};
  r.total_frames = shard.at("total_frames").get<std::size_t>();
  r.frame_list = shard.at("frame_list").get<std::string>();
  r.area_jump = shard.at("area_jump").get<double>();
  r.complete = shard.at("complete").get<bool>();
  r.manifest.settings = doc.at("settings").dump();
  for (const auto& frame : doc.at("frames")) r.manifest.frames.push_back(frame_record_from_json(frame));
  return r;
}

// The shards of OUTDIR, checked to be one complete sharding of one build, in shard order.
std::vector<ShardRecord> complete_shards(const fs::path& outdir) {
  const fs::path shards = outdir / "shards";
  std::map<std::size_t, ShardRecord> found;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(shards, ec)) {
    std::optional<ShardRecord> r = read_shard_record(entry.path());
    if (!r) continue;
    if (!found.empty()) {
      const ShardRecord& first = found.begin()->second;
      if (r->shard.count != first.shard.count || r->frame_list != first.frame_list ||
          nlohmann::json::parse(r->manifest.settings) != nlohmann::json::parse(first.manifest.settings) ||
          r->area_jump != first.area_jump)
        throw InputError(shards.string() + ": shards " + to_string(first.shard) + " and " + to_string(r->shard) +
                         " belong to different builds (sharding, frames or settings); remove the stale shard folders");
    }
    const std::size_t index = r->shard.index;
    found.emplace(index, std::move(*r));
  }
  if (found.empty()) throw InputError(shards.string() + ": no shards to merge (celkit library build --shard I/N)");
  const std::size_t count = found.begin()->second.shard.count;
  std::vector<ShardRecord> ordered;
  for (std::size_t i = 0; i < count; ++i) {
    const auto it = found.find(i);
    const std::string name = to_string(Shard{i, count});
    if (it == found.end()) throw InputError(shards.string() + ": shard " + name + " is missing; build it with --shard " + name);
    ShardRecord& r = it->second;
    const auto [begin, end] = shard_frames(r.shard, r.total_frames);
    if (!r.complete || r.manifest.frames.size() != end - begin)
      throw InputError(shard_folder(outdir, r.shard).string() + ": shard " + name + " is not complete (" +
                       std::to_string(r.manifest.frames.size()) + " of " + std::to_string(end - begin) +
                       " frames); rerun it with --shard " + name);
    ordered.push_back(std::move(r));
  }
  return ordered;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const std::optional<std::size_t> index = slash == std::string::npos ? std::nullopt : parse_count(std::string_view(text).substr(0, slash));
  const std::optional<std::size_t> count = index ? parse_count(std::string_view(text).substr(slash + 1)) : std::nullopt;
  if (!count) throw InputError("--shard " + text + ": expected I/N, the I-th of N shards counting from 0");
  if (*count == 0) throw InputError("--shard " + text + ": the number of shards must be at least 1");
  if (*index >= *count)
    throw InputError("--shard " + text + ": the shard index must be below the number of shards (0 to " +
                     std::to_string(*count - 1) + ")");
  return {*index, *count};
}

std::string to_string(const Shard& shard) { return std::to_string(shard.index) + "/" + std::to_string(shard.count); }

std::pair<std::size_t, std::size_t> shard_frames(const Shard& shard, std::size_t frames) {
  return {shard.index * frames / shard.count, (shard.index + 1) * frames / shard.count};
}

fs::path shard_folder(const fs::path& outdir, const Shard& shard) {
  char name[64];
  std::snprintf(name, sizeof name, "%04zu-of-%04zu", shard.index, shard.count);
  return outdir / "shards" / name;
}

std::string frame_list_fingerprint(const std::vector<fs::path>& frames) {
  std::uint64_t hash = kFnv1aBasis;  // over the paths, each ended by a newline
  for (const fs::path& f : frames) hash = fnv1a(f.string() + '\n', hash);
  return std::to_string(frames.size()) + ":" + to_hex(hash);
}

void write_shard_record(const fs::path& outdir, const ShardRecord& r) {
  nlohmann::json frames = nlohmann::json::array();
  for (const FrameRecord& f : r.manifest.frames) frames.push_back(to_json(f));
  const nlohmann::json doc = {{"format", kShardFormat},
                              {"version", kShardVersion},
                              {"shard",
                               {{"index", r.shard.index},
                                {"count", r.shard.count},
                                {"total_frames", r.total_frames},
                                {"frame_list", r.frame_list},
                                {"area_jump", r.area_jump},
                                {"complete", r.complete}}},
                              {"settings", nlohmann::json::parse(r.manifest.settings)},
                              {"frames", frames}};
  write_json(shard_folder(outdir, r.shard) / "shard.json", doc);
}

std::optional<ShardRecord> read_shard_record(const fs::path& folder) {
  const fs::path path = folder / "shard.json";
  if (!fs::exists(path)) return std::nullopt;
  const nlohmann::json doc = read_json(path);
  try {
    if (doc.value("format", "") != kShardFormat || doc.value("version", 0) != kShardVersion)
      throw InputError(path.string() + ": not a celkit library shard of version " + std::to_string(kShardVersion));
    ShardRecord r = shard_record_from_json(doc);
    if (r.shard.count == 0 || r.shard.index >= r.shard.count || r.total_frames < r.manifest.frames.size())
      throw InputError(path.string() + ": malformed library shard (shard " + to_string(r.shard) + ")");
    return r;
  } catch (const nlohmann::json::exception&) {
    throw InputError(path.string() + ": malformed library shard (rebuild the shard with --force)");
  }
}

MergeSummary merge_library(const fs::path& outdir) {
  if (!fs::is_directory(outdir)) throw InputError(outdir.string() + ": no such library folder");
  const OutputLock lock(outdir);  // alone: no shard is still writing
  std::vector<ShardRecord> shards = complete_shards(outdir);
  LibraryManifest manifest;
  manifest.settings = shards.front().manifest.settings;
  std::set<std::string> inputs;
  for (ShardRecord& s : shards)
    for (FrameRecord& f : s.manifest.frames) {
      if (!inputs.insert(f.input).second)
        throw InputError(shard_folder(outdir, s.shard).string() + ": frame " + f.input + " is recorded by two shards");
      manifest.frames.push_back(std::move(f));
    }
  finish_library(outdir, manifest, shards.front().area_jump);
  MergeSummary summary;
  summary.shards = shards.size();
  summary.frames = manifest.frames.size();
  for (const FrameRecord& r : manifest.frames) {
    summary.failed += r.failed();
    summary.flagged += !r.failed() && !r.flags.empty();
  }
  return summary;
}

}  // namespace celkit::pipeline
