// celkit library build --model MODEL.json -o OUTDIR FRAME... | DIR [--jobs N] [--force] [--shard I/N]
// celkit library index LIB [--neighbours K] [--reindex] [--shard I/N]; `library repair` is in repair_command.cpp,
// `library merge` and `library submit` in submit_command.cpp
#include <cstdio>

#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>
#include <celkit/pipeline/build_library.h>
#include <celkit/pipeline/library_index.h>

#include "commands.h"
#include "library_build_arguments.h"
#include "options.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutBuild =
    "Segment frames with a model: per frame a mask and an RGBA cutout, a manifest with touch-up flags, a "
    "contact sheet. Resumable: a rerun skips frames already done";

struct ShardedBuildArguments : BuildArguments {
  std::string shard;  // "I/N", or empty
};

void run_build(ShardedBuildArguments& a) {
  pipeline::LibraryBuildOptions o = build_options(a);
  if (!a.shard.empty()) o.shard = pipeline::parse_shard(a.shard);
  o.progress = terminal_progress(o.shard ? "shard " + pipeline::to_string(*o.shard) : "library");
  const pipeline::LibraryBuildSummary s = pipeline::build_library(o);
  std::printf("%zu frames: %zu built, %zu already done, %zu failed, %zu flagged for a look; %.2f s\n", s.frames,
              s.built, s.skipped, s.failed, s.flagged, s.seconds);
  if (o.shard)
    std::printf("shard %s in %s; when every shard is done: celkit library merge %s\n", pipeline::to_string(*o.shard).c_str(),
                pipeline::shard_folder(o.output, *o.shard).c_str(), o.output.c_str());
  else
    std::printf("outputs in %s (masks/, cutouts/, manifest.json, contact_sheet.png)\n", o.output.c_str());
  // A shard records a frame that failed and ends well, so that its Slurm task does not hold the
  // merge back; the merge reports every failed frame.
  if (s.failed && o.shard)
    std::printf("%zu of the shard's frames failed; recorded, and the merge will report them\n", s.failed);
  else if (s.failed)
    throw InputError(std::to_string(s.failed) + " of " + std::to_string(s.frames) +
                     " frames failed; their errors are in " + (o.output / "manifest.json").string());
}

constexpr const char* kAboutIndex =
    "Index a library for re-sequencing: each frame's nearest frames by the Hausdorff distance between "
    "silhouettes, the neighbour graph and its Isomap embedding, cached in LIB/index.json (rebuilt when frames "
    "change), and the default jump threshold";

struct IndexArguments {
  std::filesystem::path library;
  pipeline::LibraryIndexOptions index;
  std::string shard;  // "I/N", or empty
};

void run_index_shard(const IndexArguments& a, const pipeline::CharacterLibrary& library) {
  const pipeline::Shard shard = pipeline::parse_shard(a.shard);
  const pipeline::IndexShardSummary s = pipeline::index_library_shard(library, a.index, shard);
  std::printf("neighbours of %zu frames (shard %s), %zu exact distances, in %.2f s\n", s.frames,
              pipeline::to_string(shard).c_str(), s.exact_distances, s.seconds);
  std::printf("when every shard is done: celkit library index %s\n", a.library.c_str());
}

void run_index(IndexArguments& a) {
  a.index.progress = terminal_progress(a.shard.empty() ? "index" : "index " + a.shard);
  const pipeline::CharacterLibrary library(a.library);
  if (!a.shard.empty()) return run_index_shard(a, library);
  const pipeline::LibraryIndex index = pipeline::library_index(library, a.index);
  std::size_t usable = 0, edges = 0;
  for (std::size_t i = 0; i < library.size(); ++i) {
    usable += library.unusable(i).empty();
    edges += index.graph.edges[i].size();
  }
  std::printf("%zu frames (%zu usable), %zu graph edges, %d component%s; %s in %.2f s\n", library.size(), usable,
              edges / 2, index.embedding.components, index.embedding.components == 1 ? "" : "s",
              !index.rebuilt ? "read from the cache" : index.from_shards ? "joined from its row shards" : "built",
              index.seconds);
  if (index.rebuilt)
    std::printf("%zu exact distances; neighbours proven exact for %zu frames\n", index.exact_distances, index.exact_frames);
  std::printf("default jump threshold %.2f px (90th percentile of %zu consecutive-frame distances)\n",
              index.default_max_jump, index.consecutive.size());
  std::printf("index in %s\n", (a.library / "index.json").c_str());
}

}  // namespace

void add_library_command(CLI::App& app) {
  CLI::App* library = app.add_subcommand("library", "Character library: masks, cutouts and a manifest");
  library->require_subcommand(1);
  const auto [build, a] = add_command<ShardedBuildArguments>(*library, "build", kAboutBuild, run_build);
  add_build_options(build, *a);
  build->add_option("--shard", a->shard,
                    "Build only shard I of N (counting from 0): the I-th of N runs of consecutive frames, for "
                    "`library merge` to join; shards may run at once into one OUTDIR");

  const auto [index, ia] = add_command<IndexArguments>(*library, "index", kAboutIndex, run_index);
  index->add_option("library", ia->library, "The library folder (celkit library build)")->required();
  add_library_index_options(index, ia->index);
  index->add_option("--shard", ia->shard,
                    "Find only the neighbours of shard I of N's frames (counting from 0), into LIB/shards/; a run "
                    "without --shard then joins the shards' rows instead of searching");
  add_library_repair(*library);
  add_library_scale(*library);
}

}  // namespace celkit::cli
