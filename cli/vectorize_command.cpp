// celkit vectorize SCAN... -o OUT   (OUT a .json file for one scan, else a folder) [--svg]
#include <cstdio>

#include <celkit/core/frame_sequence.h>
#include <celkit/pipeline/vectorize_job.h>

#include "commands.h"
#include "options.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutVectorize =
    "Scanned line art to stroke graphs (BetweenIT Sec. 3.1): centrelines with thickness, junctions and ends as "
    "salient points; per scan the graph JSON, an SVG and an overlay on the scan";

struct VectorizeArguments {
  std::vector<std::string> scans;
  std::string output;
  bool svg = true;
  vectorize::ConsolidateOptions consolidate;
};

void run_vectorize(const VectorizeArguments& a) {
  pipeline::VectorizeJobOptions options;
  options.scans = expand_frame_arguments(a.scans);
  options.output = a.output;
  options.vectorize.consolidate = a.consolidate;
  options.progress = terminal_progress("scans");
  for (const auto& r : pipeline::run_vectorize_job(options)) {
    std::printf("%s: %zu strokes in %zu lines%s (%zu faint marks), %zu junctions, %zu ends, %zu corners in %.3f s -> %s\n",
                r.scan.c_str(), r.strokes, r.lines, r.report.consolidated ? " (consolidated)" : "", r.report.faint_marks,
                r.junctions, r.ends, r.corners, r.seconds, r.graph.c_str());
  }
}

}  // namespace

void add_vectorize_command(CLI::App& app) {
  const auto [cmd, args] = add_command<VectorizeArguments>(app, "vectorize", kAboutVectorize, run_vectorize);
  cmd->add_option("scans", args->scans, "Scans: files, folders, or quoted glob patterns")->required();
  cmd->add_option("-o,--output", args->output, "A .json file (one scan), or a folder")->required();
  cmd->add_flag("--svg", args->svg, "Write the SVG beside the JSON (always on; kept for the documented form)");
  add_consolidate_options(cmd, args->consolidate);
}

}  // namespace celkit::cli
