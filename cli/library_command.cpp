// celkit library build --model MODEL.json -o OUTDIR FRAME... | DIR [--jobs N] [--force]
// celkit library index LIB [--neighbours K] [--reindex]; `library repair` is in repair_command.cpp
#include <cstdio>

#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>
#include <celkit/pipeline/build_library.h>
#include <celkit/pipeline/library_index.h>

#include "commands.h"
#include "options.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutBuild =
    "Segment frames with a model: per frame a mask and an RGBA cutout, a manifest with touch-up flags, a "
    "contact sheet. Resumable: a rerun skips frames already done";

struct BuildArguments {
  pipeline::LibraryBuildOptions build;
  std::vector<std::string> frames;  // as typed: files, folders, patterns
  bool libsvm = false;
  std::string method = segment::to_string(pipeline::LibraryBuildOptions{}.method);
};

void run_build(BuildArguments& a) {
  pipeline::LibraryBuildOptions& o = a.build;
  o.frames = expand_frame_arguments(a.frames);
  o.classification = a.libsvm ? segment::Classification::Libsvm : segment::Classification::Tabulated;
  o.method = segment::parse_method(a.method);
  o.progress = terminal_progress("library");
  const pipeline::LibraryBuildSummary s = pipeline::build_library(o);
  std::printf("%zu frames: %zu built, %zu already done, %zu failed, %zu flagged for a look; %.2f s\n", s.frames,
              s.built, s.skipped, s.failed, s.flagged, s.seconds);
  std::printf("outputs in %s (masks/, cutouts/, manifest.json, contact_sheet.png)\n", o.output.c_str());
  if (s.failed)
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
};

void run_index(IndexArguments& a) {
  a.index.progress = terminal_progress("index");
  const pipeline::CharacterLibrary library(a.library);
  const pipeline::LibraryIndex index = pipeline::library_index(library, a.index);
  std::size_t usable = 0, edges = 0;
  for (std::size_t i = 0; i < library.size(); ++i) {
    usable += library.unusable(i).empty();
    edges += index.graph.edges[i].size();
  }
  std::printf("%zu frames (%zu usable), %zu graph edges, %d component%s; %s in %.2f s\n", library.size(), usable,
              edges / 2, index.embedding.components, index.embedding.components == 1 ? "" : "s",
              index.rebuilt ? "built" : "read from the cache", index.seconds);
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
  const auto [build, a] = add_command<BuildArguments>(*library, "build", kAboutBuild, run_build);
  pipeline::LibraryBuildOptions& o = a->build;
  build->add_option("--model", o.model, "Segmentation model (celkit segment train)")->required();
  add_output_folder(build, o.output);
  build->add_option("frames", a->frames, "Frames: files, folders, or quoted glob patterns, in sequence order")
      ->required();
  build->add_option("-j,--jobs", o.jobs, "Frames in parallel (0 = all cores)")->check(CLI::Range(0, 256));
  build->add_flag("--force", o.force, "Redo frames already done");
  build->add_flag("--largest-only", o.morphology.largest_only, "Keep only the largest region of each mask");
  build->add_option("--min-area", o.morphology.min_area,
                    "Also keep regions of at least this many pixels (default: 10000 px per 720x480 frame, "
                    "scaled to the frame)");
  build->add_option("--keep-holes-above", o.morphology.keep_holes_above,
                    "Leave holes of more than this many pixels open (default: fill every hole)");
  build->add_option("--method", a->method,
                    "auto: line-art if the model's character class covers less than 85 % of its silhouette on the "
                    "training frames (line drawings), else exposure; exposure: each frame's channels matched to the training frames' exposure before the SVM (undoes "
                    "film flicker); paper: the frame's colours as they are (de Juan & Bodenheimer Sec. 3); line-art: "
                    "for line drawings on paper, the region the ink encloses, filled across gaps in the outline by a "
                    "graph cut (LazyBrush)")
      ->check(CLI::IsMember({"auto", "paper", "exposure", "line-art"}))
      ->capture_default_str();
  build->add_option("--paper-cut-cost", o.line_art.paper_cut_cost,
                    "line-art: cost of cutting through paper against 1 beside the ink; a gap in an outline closes "
                    "when the ink around the pocket behind it is longer than this + 1 times the gap")
      ->check(CLI::Range(1e-3, 1e6))
      ->capture_default_str();
  build->add_option("--outline-margin", o.line_art.outline_margin,
                    "line-art: pixels the silhouette is drawn outside the ink's outer edge")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  build->add_option("--min-confidence", o.min_confidence,
                    "Flag frames (low_confidence) whose confidence is below this: the fraction of the mask that "
                    "clean-up left as the classifier decided it")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  build->add_flag("--libsvm", a->libsvm, "Classify with libsvm's svm_predict per pixel (slow; for checking)");

  const auto [index, ia] = add_command<IndexArguments>(*library, "index", kAboutIndex, run_index);
  index->add_option("library", ia->library, "The library folder (celkit library build)")->required();
  add_library_index_options(index, ia->index);
  add_library_repair(*library);
}

}  // namespace celkit::cli
