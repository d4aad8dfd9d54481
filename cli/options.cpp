#include "options.h"

#include <map>

#include <CLI/CLI.hpp>

namespace celkit::cli {

contour::ContourOptions ContourChoices::contour_options() const {
  const std::map<std::string, contour::Alignment> alignments{{"best", contour::Alignment::BestOverlap},
                                                              {"centroid", contour::Alignment::Centroid},
                                                              {"icp", contour::Alignment::Icp},
                                                              {"none", contour::Alignment::None}};
  contour::ContourOptions options;
  options.alignment = alignments.at(alignment);
  options.key_spacing = key_spacing;
  return options;
}

void add_keys(CLI::App* cmd, std::filesystem::path& key_a, std::filesystem::path& key_b, const std::string& what) {
  cmd->add_option("key_a", key_a, "Key A: " + what)->required()->check(CLI::ExistingFile);
  cmd->add_option("key_b", key_b, "Key B")->required()->check(CLI::ExistingFile);
}

void add_skeleton_options(CLI::App* cmd, std::filesystem::path& skeleton_a, std::filesystem::path& skeleton_b) {
  cmd->add_option("--skeleton-a", skeleton_a,
                  "Skeletal interpolation (TweenMaker): key A's skeleton JSON (joints, bones, optional joint paths; "
                  "see the README)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--skeleton-b", skeleton_b,
                  "Key B's skeleton, with key A's ids (default: fitted by least squares from the stroke correspondence)")
      ->check(CLI::ExistingFile);
}

void add_layer_inputs(CLI::App* cmd, pipeline::LayerKeyFiles& f, ContourChoices& in) {
  add_keys(cmd, f.key_a, f.key_b, "an image (a cutout)");
  cmd->add_option("--layers-a", f.layers_a, "Key A's layer partition: label PNG, value k = layer k, 0 = none")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--layers-b", f.layers_b, "Key B's layer partition")->required()->check(CLI::ExistingFile);
  cmd->add_option("--layer-names", f.layer_names,
                  "JSON naming the layers {\"1\": \"head\", ...} with an optional \"paint_order\": [back, ..., front]")
      ->check(CLI::ExistingFile);
  cmd->add_option("--edits", f.edits, "Edits JSON: per layer ICP point pairs and constraint points")
      ->check(CLI::ExistingFile);
  cmd->add_option("--align", in.alignment,
                  "Layer alignment before the contour fit: centroid (the paper's), icp (rigid, on the contours), none, "
                  "or best (whichever overlaps the keys most)")
      ->check(CLI::IsMember({"best", "centroid", "icp", "none"}))
      ->capture_default_str();
  cmd->add_option("--key-spacing", in.key_spacing, "Distance between the key planes of the implicit surface, px")
      ->check(CLI::Range(1.0, 1e5))
      ->capture_default_str();
}

void add_layer_job(CLI::App* cmd, pipeline::LayerJobOptions& job, ContourChoices& choices) {
  add_layer_inputs(cmd, job.keys, choices);
  add_timing(cmd, job.timing, job.timing);
  add_output_folder(cmd, job.output);
}

void add_timing(CLI::App* cmd, std::string& timing, const std::string& fallback) {
  cmd->add_option("--timing", timing, "Inbetween times: a list of t in (0,1), even:N or slow-in-out:N (default: " +
                                          fallback + ")");
}

void add_keep_still(CLI::App* cmd, bool& keep_still) {
  cmd->add_option("--keep-still", keep_still,
                  "Where the keys are the same image, or moved by under a pixel, and the inbetween shows only "
                  "that, keep the keys' cross-dissolve (false: every pixel from the contour and the registration)")
      ->capture_default_str();
}

void add_output_folder(CLI::App* cmd, std::filesystem::path& output) {
  cmd->add_option("-o,--output", output, "Output folder")->required();
}

void add_json_flag(CLI::App* cmd, bool& json) { cmd->add_flag("--json", json, "Print one JSON object instead of text"); }

void add_consolidate_options(CLI::App* cmd, vectorize::ConsolidateOptions& o) {
  const std::map<std::string, vectorize::Consolidate> modes{
      {"auto", vectorize::Consolidate::Auto}, {"on", vectorize::Consolidate::On}, {"off", vectorize::Consolidate::Off}};
  cmd->add_option("--consolidate", o.mode,
                  "Rough keys: passes drawn side by side become one stroke along the bundle's centre, and overshoots "
                  "past corners are pruned. auto: when the key's lines break more often than every ~20 line widths")
      ->transform(CLI::CheckedTransformer(modes).description(""))
      ->type_name("auto|on|off")
      ->default_str("auto");
  cmd->add_option("--bundle-gap", o.gap_widths, "Consolidating: passes closer than this many line widths are one bundle")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 20.0));
  cmd->add_option("--overshoot", o.overshoot_widths,
                  "Consolidating: a spur from a junction shorter than this many line widths is an overshoot")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
}

void add_library_index_options(CLI::App* command, pipeline::LibraryIndexOptions& o) {
  command->add_option("--neighbours", o.index.neighbours, "Nearest frames kept per frame (the graph's k)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  command->add_flag("--reindex", o.force, "Rebuild the index even if LIB/index.json is current");
}

void MatcherChoices::apply(pipeline::TweenJobOptions& job) const {
  job.matcher = matcher == "kort" ? pipeline::Matcher::kort : pipeline::Matcher::betweenit;
  if (paths == "coons") job.paths = pipeline::PathModel::coons;
  else if (paths == "spiral") job.paths = pipeline::PathModel::spiral;
  else if (paths == "linear" || job.tween.linear) job.paths = pipeline::PathModel::linear;
  pipeline::check_matcher_paths(job.matcher, job.paths.value_or(pipeline::default_paths(job.matcher)));
  job.kort.unassigned = unassigned == "fade" ? kort::Unassigned::fade : kort::Unassigned::hold;
  job.kort.matching.seed = seed;
  job.kort.matching.translation_scale = translation_unit;
}

void add_matcher_options(CLI::App* command, MatcherChoices& c) {
  command->add_option("--matcher", c.matcher,
                      "betweenit: correspondence tracing of strokes (BetweenIT); kort: Kort's chain matcher with "
                      "relation rules and a lowest-cost assignment")
      ->check(CLI::IsMember({"betweenit", "kort"}))
      ->capture_default_str();
  command->add_option("--paths", c.paths,
                      "Vertex paths: spiral (BetweenIT's logarithmic spirals; the default with betweenit), coons "
                      "(Coons patches between Kort's animation paths; the default with kort), linear (straight, "
                      "the baseline, with either)")
      ->check(CLI::IsMember({"spiral", "coons", "linear"}));
  command->add_option("--unassigned", c.unassigned,
                      "Kort: chains without a partner hold (key A's, then key B's from t = 1/2) or fade (thin out "
                      "and in)")
      ->check(CLI::IsMember({"hold", "fade"}))
      ->capture_default_str();
  command->add_option("--seed", c.seed, "Kort: the seed of its Metropolis optimisation")->capture_default_str();
  add_translation_unit(command, c.translation_unit);
}

void add_translation_unit(CLI::App* command, std::optional<double>& unit) {
  command
      ->add_option_function<std::string>(
          "--translation-unit", [&unit](const std::string& v) { unit = v == "auto" ? std::nullopt : std::optional(std::stod(v)); },
          "Kort: the length a chain's translation is measured in, as a fraction of the canvas diagonal, or auto: "
          "1.5 times the distance that 95 % of the keys' lines move by, beyond the drawing's own shift and stretch "
          "(within 0.01-0.15); the manifest records the value used")
      ->check(CLI::IsMember({"auto"}) | CLI::Range(0.005, 1.0))
      ->default_str("auto");
}

}  // namespace celkit::cli
