#include "library_build_arguments.h"

#include <charconv>
#include <fstream>

#include <CLI/CLI.hpp>

#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>

#include "options.h"

namespace celkit::cli {
namespace fs = std::filesystem;
namespace {

// The shortest text that reads back as the same double.
std::string exact(double value) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, value);
  return std::string(text, end);
}

std::vector<std::string> listed_frames(const fs::path& list) {
  std::ifstream in(list);
  if (!in) throw InputError(list.string() + ": cannot read the frame list");
  std::vector<std::string> frames;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) frames.push_back(line);
  if (frames.empty()) throw InputError(list.string() + ": the frame list is empty");
  return frames;
}

}  // namespace

void add_build_options(CLI::App* command, BuildArguments& a) {
  pipeline::LibraryBuildOptions& o = a.build;
  command->add_option("--model", o.model, "Segmentation model (celkit segment train)")->required();
  add_output_folder(command, o.output);
  CLI::Option* frames =
      command->add_option("frames", a.frames, "Frames: files, folders, or quoted glob patterns, in sequence order");
  CLI::Option* list =
      command->add_option("--frames-from", a.frames_from, "A file listing the frames, one path a line, in sequence order")
          ->check(CLI::ExistingFile);
  frames->excludes(list);
  command->add_option("-j,--jobs", o.jobs, "Frames in parallel (0 = all cores)")->check(CLI::Range(0, 256));
  command->add_flag("--force", o.force, "Redo frames already done");
  command->add_flag("--largest-only", o.morphology.largest_only, "Keep only the largest region of each mask");
  command->add_option("--min-area", o.morphology.min_area,
                      "Also keep regions of at least this many pixels (default: 10000 px per 720x480 frame, "
                      "scaled to the frame)");
  command->add_option("--keep-holes-above", o.morphology.keep_holes_above,
                      "Leave holes of more than this many pixels open (default: fill every hole)");
  command->add_option("--method", a.method,
                      "auto: line-art if the model's character class covers less than 85 % of its silhouette on the "
                      "training frames (line drawings), else exposure; exposure: each frame's channels matched to the "
                      "training frames' exposure before the SVM (undoes film flicker); paper: the frame's colours as "
                      "they are (de Juan & Bodenheimer Sec. 3); line-art: for line drawings on paper, the region the "
                      "ink encloses, filled across gaps in the outline by a graph cut (LazyBrush)")
      ->check(CLI::IsMember({"auto", "paper", "exposure", "line-art"}))
      ->capture_default_str();
  command->add_option("--paper-cut-cost", o.line_art.paper_cut_cost,
                      "line-art: cost of cutting through paper against 1 beside the ink; a gap in an outline closes "
                      "when the ink around the pocket behind it is longer than this + 1 times the gap")
      ->check(CLI::Range(1e-3, 1e6))
      ->capture_default_str();
  command->add_option("--outline-margin", o.line_art.outline_margin,
                      "line-art: pixels the silhouette is drawn outside the ink's outer edge")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  command->add_option("--min-confidence", o.min_confidence,
                      "Flag frames (low_confidence) whose confidence is below this: the fraction of the mask that "
                      "clean-up left as the classifier decided it")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  command->add_flag("--libsvm", a.libsvm, "Classify with libsvm's svm_predict per pixel (slow; for checking)");
}

pipeline::LibraryBuildOptions build_options(const BuildArguments& a) {
  pipeline::LibraryBuildOptions o = a.build;
  if (a.frames.empty() && a.frames_from.empty()) throw InputError("no frames given (list them, or --frames-from FILE)");
  o.frames = expand_frame_arguments(a.frames_from.empty() ? a.frames : listed_frames(a.frames_from));
  o.classification = a.libsvm ? segment::Classification::Libsvm : segment::Classification::Tabulated;
  o.method = segment::parse_method(a.method);
  return o;
}

std::vector<std::string> task_command(const BuildArguments& a) {
  const pipeline::LibraryBuildOptions& o = a.build;
  std::vector<std::string> words = {fs::read_symlink("/proc/self/exe").string(), "library", "build",
                                    "--model", fs::absolute(o.model).lexically_normal().string(),
                                    "-o", fs::absolute(o.output).lexically_normal().string(),
                                    "--jobs", std::to_string(o.jobs),
                                    "--method", a.method,
                                    "--min-area", exact(o.morphology.min_area),
                                    "--keep-holes-above", exact(o.morphology.keep_holes_above),
                                    "--paper-cut-cost", exact(o.line_art.paper_cut_cost),
                                    "--outline-margin", std::to_string(o.line_art.outline_margin),
                                    "--min-confidence", exact(o.min_confidence)};
  if (o.force) words.push_back("--force");
  if (o.morphology.largest_only) words.push_back("--largest-only");
  if (a.libsvm) words.push_back("--libsvm");
  return words;
}

}  // namespace celkit::cli
