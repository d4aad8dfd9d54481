#pragma once
// The options several subcommands share, declared once: the layer jobs' inputs (`contour`,
// `inbetween`, `eval inbetween`), a pair of keys, a timing chart, an output folder, --json, and
// the vectorizer's consolidation of rough keys (`vectorize`, `eval vectorize`).
#include <filesystem>
#include <optional>
#include <string>

#include <celkit/pipeline/contour_job.h>
#include <celkit/pipeline/layer_keys.h>
#include <celkit/pipeline/library_index.h>
#include <celkit/pipeline/tween_job.h>
#include <celkit/vectorize/consolidation.h>

namespace CLI {
class App;
}

namespace celkit::cli {

// The contour fit's choices as typed: --align and --key-spacing.
struct ContourChoices {
  std::string alignment = "best";
  double key_spacing = contour::kDefaultKeySpacing;

  contour::ContourOptions contour_options() const;
};

// The positional keys, --layers-a/-b, --layer-names, --edits, --align and --key-spacing.
void add_layer_inputs(CLI::App* command, pipeline::LayerKeyFiles& files, ContourChoices& choices);

// A layer job's options: add_layer_inputs, then --timing and -o.
void add_layer_job(CLI::App* command, pipeline::LayerJobOptions& job, ContourChoices& choices);

// Two positional key files; `what` says what a key may be.
void add_keys(CLI::App* command, std::filesystem::path& key_a, std::filesystem::path& key_b, const std::string& what);

void add_timing(CLI::App* command, std::string& timing, const std::string& fallback);
// --keep-still: the raster inbetween keeps the keys where nothing moved (register/still_pixels.h).
void add_keep_still(CLI::App* command, bool& keep_still);
void add_output_folder(CLI::App* command, std::filesystem::path& output);
void add_json_flag(CLI::App* command, bool& json);

// --skeleton-a and --skeleton-b: skeletal interpolation (tween/skeleton.h).
void add_skeleton_options(CLI::App* command, std::filesystem::path& skeleton_a, std::filesystem::path& skeleton_b);

// --matcher, --paths, --unassigned, --seed and --translation-unit as typed (`tween`).
struct MatcherChoices {
  std::string matcher = "betweenit", paths, unassigned = "hold";
  std::uint64_t seed = 1;
  std::optional<double> translation_unit;  // auto

  // Into the job's options; throws InputError for a matcher and paths that do not go together.
  void apply(pipeline::TweenJobOptions& job) const;
};
void add_matcher_options(CLI::App* command, MatcherChoices& choices);
// --translation-unit auto|F (kort_matching.h's translation_scale; nullopt for auto).
void add_translation_unit(CLI::App* command, std::optional<double>& unit);

// --neighbours and --reindex: the frame index (library_index.h).
void add_library_index_options(CLI::App* command, pipeline::LibraryIndexOptions& options);

// --consolidate auto|on|off, --bundle-gap and --overshoot.
void add_consolidate_options(CLI::App* command, vectorize::ConsolidateOptions& options);

}  // namespace celkit::cli
