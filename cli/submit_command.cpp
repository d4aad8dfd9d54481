// celkit library merge OUTDIR
// celkit library submit --slurm [--array-size N] [--wait] [--index [--neighbours K]] [--sbatch OPTION]...
//     <library build options> FRAME...
// Archive scale (README): a library built as shards, on one machine or as a Slurm array job.
#include <cstdio>

#include <celkit/core/error.h>
#include <celkit/pipeline/library_index.h>
#include <celkit/pipeline/library_shards.h>
#include <celkit/pipeline/slurm_submit.h>

#include "commands.h"
#include "library_build_arguments.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutMerge =
    "Join a library's shards (library build --shard I/N) into its manifest and contact sheet, once every shard is "
    "done; the result is the library an unsharded build makes";

struct MergeArguments {
  std::filesystem::path library;
};

void run_merge(MergeArguments& a) {
  const pipeline::MergeSummary s = pipeline::merge_library(a.library);
  std::printf("%zu shards merged: %zu frames, %zu failed, %zu flagged for a look\n", s.shards, s.frames, s.failed,
              s.flagged);
  std::printf("outputs in %s (masks/, cutouts/, manifest.json, contact_sheet.png)\n", a.library.c_str());
  if (s.failed)
    throw InputError(std::to_string(s.failed) + " of " + std::to_string(s.frames) + " frames failed; their errors are in " +
                     (a.library / "manifest.json").string());
}

constexpr const char* kAboutSubmit =
    "Build a library on a Slurm cluster: an array job whose tasks build its shards, then a merge that runs once "
    "every task has succeeded. The scripts stay in OUTDIR/slurm/ to read, edit and resubmit";

struct SubmitArguments : BuildArguments {
  bool slurm = false;
  std::size_t tasks = 0;
  std::vector<std::string> sbatch_options;
  bool wait = false;
  bool index = false;
  pipeline::LibraryIndexOptions index_options;
};

void run_submit(SubmitArguments& a) {
  if (!a.slurm) throw InputError("library submit: name the scheduler (--slurm; the only one celkit drives)");
  if (a.build.jobs == 0) a.build.jobs = 1;  // one CPU per task unless asked: Slurm runs tasks side by side
  const pipeline::LibraryBuildOptions build = build_options(a);
  pipeline::SlurmSubmitOptions o;
  o.output = build.output;
  o.frames = build.frames;
  o.build_command = task_command(a);
  const std::string library = std::filesystem::absolute(o.output).lexically_normal().string();
  o.merge_command = {o.build_command.front(), "library", "merge", library};
  if (a.index)
    o.index_command = {o.build_command.front(), "library", "index", library, "--neighbours",
                       std::to_string(a.index_options.index.neighbours)};
  o.tasks = a.tasks;
  o.cpus_per_task = build.jobs > 0 ? build.jobs : 1;
  o.sbatch_options = a.sbatch_options;
  o.wait = a.wait;
  o.progress = terminal_progress("slurm");
  const pipeline::SlurmSubmission s = pipeline::submit_library_build(o);
  std::printf("submitted %zu frames as Slurm array job %s (%zu tasks), merge job %s after it", o.frames.size(),
              s.jobs[0].c_str(), s.tasks, s.jobs[1].c_str());
  if (s.jobs.size() == 4) std::printf(", then index array job %s and its join %s", s.jobs[2].c_str(), s.jobs[3].c_str());
  std::printf("\n");
  std::printf("scripts and logs in %s\n", (o.output / "slurm").c_str());
  if (a.wait) std::printf("library built and merged in %.2f s; outputs in %s\n", s.seconds, o.output.c_str());
}

}  // namespace

void add_library_scale(CLI::App& library) {
  const auto [merge, ma] = add_command<MergeArguments>(library, "merge", kAboutMerge, run_merge);
  merge->add_option("library", ma->library, "The library folder the shards were built into")->required();

  const auto [submit, a] = add_command<SubmitArguments>(library, "submit", kAboutSubmit, run_submit);
  submit->add_flag("--slurm", a->slurm, "Submit to Slurm (sbatch --array, then sbatch --dependency=afterok)");
  submit->add_option("--array-size", a->tasks, "Array tasks, one shard each (default: one per 500 frames)")
      ->check(CLI::Range(1, 100000));
  submit->add_option("--sbatch", a->sbatch_options,
                     "An option for every sbatch call, as sbatch takes it (repeatable), e.g. --sbatch=--partition=big")
      ->allow_extra_args(false);  // one value each time, so frames after it stay frames
  submit->add_flag("--wait", a->wait, "Follow the jobs until the merge ends, with progress; fail if a task fails");
  submit->add_flag("--index", a->index,
                   "Then index the library for re-sequencing the same way: an array of row shards (library index "
                   "--shard), then their join");
  submit->add_option("--neighbours", a->index_options.index.neighbours, "With --index: nearest frames kept per frame")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  add_build_options(submit, *a);  // --jobs: frames in parallel within a task, and its --cpus-per-task
}

}  // namespace celkit::cli
