// celkit skeleton propose KEY -o S.json
#include <cstdio>

#include <celkit/pipeline/skeleton_proposal.h>

#include "commands.h"
#include "options.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutPropose =
    "A first disjoint skeleton for a key, to correct and pass to celkit tween --skeleton-a: bones along the medial "
    "axis of the drawing's filled silhouette, split where it bends, joints where they meet";

struct ProposeArguments {
  std::filesystem::path key, output;
  pipeline::SkeletonProposalOptions options;
};

void run_propose(const ProposeArguments& a) {
  const pipeline::SkeletonProposalSummary s = pipeline::run_skeleton_proposal(a.key, a.output, a.options);
  std::printf("%zu bones, %zu joints in %zu part(s) -> %s; look at %s\n", s.bones, s.joints, s.parts, a.output.c_str(),
              s.preview.c_str());
}

}  // namespace

void add_skeleton_command(CLI::App& app) {
  CLI::App* skeleton = app.add_subcommand("skeleton", "Skeletons for skeletal interpolation (TweenMaker)");
  skeleton->require_subcommand(1);
  const auto [cmd, a] = add_command<ProposeArguments>(*skeleton, "propose", kAboutPropose, run_propose);
  cmd->add_option("key", a->key, "The key: .json stroke graph, .svg centrelines, or a scan")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", a->output, "The skeleton JSON to write (a preview .png is written beside it)")->required();
  cmd->add_option("--spur-radii", a->options.spur_radii,
                  "Prune end branches shorter than this many half widths of the silhouette where they leave")
      ->check(CLI::Range(0.0, 1e3))
      ->capture_default_str();
  cmd->add_option("--bend-radii", a->options.bend_radii,
                  "Split a branch into bones where it strays from straight by more than this many of its half widths")
      ->check(CLI::Range(0.05, 1e3))
      ->capture_default_str();
}

}  // namespace celkit::cli
