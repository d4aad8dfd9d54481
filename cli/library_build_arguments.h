#pragma once
// `celkit library build`'s options, declared once for the commands that build a library: `library
// build` itself and `library submit`, whose Slurm tasks run `library build` with the same options
// (task_command gives them back as a command line).
#include <string>
#include <vector>

#include <celkit/pipeline/build_library.h>

namespace CLI {
class App;
}

namespace celkit::cli {

struct BuildArguments {
  pipeline::LibraryBuildOptions build;
  std::vector<std::string> frames;  // as typed: files, folders, patterns
  std::filesystem::path frames_from;  // a file listing frames, one path a line
  bool libsvm = false;
  std::string method = segment::to_string(pipeline::LibraryBuildOptions{}.method);
};

// --model, -o, the frames (positional, or --frames-from), --jobs, --force and the segmentation
// options.
void add_build_options(CLI::App* command, BuildArguments& arguments);

// The options as the library job takes them: the frames expanded, the method parsed. Throws
// InputError if there are no frames or the list file cannot be read.
pipeline::LibraryBuildOptions build_options(const BuildArguments& arguments);

// `celkit library build` with these options, without frames or shard: the program's own path,
// then every option with its value, the model and OUTDIR as absolute paths.
std::vector<std::string> task_command(const BuildArguments& arguments);

}  // namespace celkit::cli
