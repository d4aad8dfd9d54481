#pragma once
// A library built in shards (README, "Archive scale"): `celkit library build --shard I/N` builds
// the I-th of N runs of consecutive frames into the shared OUTDIR, and `celkit library merge`
// joins them. Shards run side by side (on one machine or as the tasks of a Slurm array job,
// slurm_submit.h); each keeps its records in its own folder,
//
//   OUTDIR/shards/IIII-of-NNNN/shard.json   format "celkit-library-shard", version 1
//
// holding the shard, the frame list's fingerprint, the build settings, the records of its frames
// in sequence order and whether it finished. The masks and cutouts go where an unsharded build
// puts them. The merge checks that every shard of one sharding of one frame list is there and
// complete, then runs the whole-sequence step (library_sequence.h) on their records.
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>

#include <celkit/pipeline/library_manifest.h>

namespace celkit::pipeline {

struct Shard {
  std::size_t index = 0, count = 1;  // 0 <= index < count
};

// Parses "I/N". Throws InputError naming the text unless 0 <= I < N.
Shard parse_shard(const std::string& text);
std::string to_string(const Shard& shard);  // "I/N"

// The frames [begin, end) of `frames` that a shard builds: N runs of consecutive frames whose
// lengths differ by at most one.
std::pair<std::size_t, std::size_t> shard_frames(const Shard& shard, std::size_t frames);

// OUTDIR/shards/IIII-of-NNNN.
std::filesystem::path shard_folder(const std::filesystem::path& outdir, const Shard& shard);

struct ShardRecord {
  Shard shard;
  std::size_t total_frames = 0;   // frames of the whole build
  std::string frame_list;         // fingerprint of the whole build's frame list (frame_list_fingerprint)
  double area_jump = 0.2;         // the build's setting, for the merge's sequence flags
  bool complete = false;          // every frame of the shard built (or recorded as failed)
  LibraryManifest manifest;       // settings, and the records of the shard's frames done so far
};

std::string frame_list_fingerprint(const std::vector<std::filesystem::path>& frames);

// Writes shard.json atomically into the shard's folder.
void write_shard_record(const std::filesystem::path& outdir, const ShardRecord& record);
// Reads a shard folder's shard.json if it has one. Throws InputError naming the file if it is
// malformed.
std::optional<ShardRecord> read_shard_record(const std::filesystem::path& folder);

struct MergeSummary {
  std::size_t shards = 0, frames = 0, failed = 0, flagged = 0;
};

// Joins OUTDIR's shards into OUTDIR/manifest.json and its contact sheet, holding OUTDIR's lock
// alone. Throws InputError, before writing anything, if OUTDIR has no shards, if shards of
// different shardings, frame lists or settings are mixed, if a shard is missing or incomplete,
// or if a frame is recorded twice.
MergeSummary merge_library(const std::filesystem::path& outdir);

}  // namespace celkit::pipeline
