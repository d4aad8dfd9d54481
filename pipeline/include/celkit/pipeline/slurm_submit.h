#pragma once
// A library built on a Slurm cluster (README, "Archive scale"): an array job whose tasks build
// the shards (library_shards.h), then a job that merges them once every task has succeeded
// (sbatch --dependency=afterok), and if asked the frame index the same way: an array of row
// shards (library_index.h), then the join. Slurm does the scheduling; celkit only writes the
// scripts, submits them as a chain, each job after the one before, and, if asked, follows them.
// Everything submitted is kept in OUTDIR/slurm/:
//
//   frames.txt         the frame list, one path a line, which every task reads (--frames-from)
//   build.sbatch       the array job: task I runs `celkit library build ... --shard I/N`
//   merge.sbatch       the merge: `celkit library merge OUTDIR`
//   index.sbatch       with the index: task I runs `celkit library index OUTDIR --shard I/N`
//   index-join.sbatch  with the index: `celkit library index OUTDIR`
//   jobs.json          the job ids and the sbatch command lines
//   logs/              each job's (each task's) output
//
// so a user can read the scripts, edit them and submit them again by hand.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <celkit/core/progress.h>

namespace celkit::pipeline {

struct SlurmSubmitOptions {
  std::filesystem::path output;                 // OUTDIR
  std::vector<std::filesystem::path> frames;    // the whole build's frames, in sequence order
  // The task's command: the library build with every option it was given, but no frames and no
  // shard. The submit adds --frames-from and --shard "$SLURM_ARRAY_TASK_ID/N".
  std::vector<std::string> build_command;
  std::vector<std::string> merge_command;       // the merge's command line
  std::vector<std::string> index_command;       // the index's, without --shard; empty: no index
  std::size_t tasks = 0;                        // array tasks (shards); 0 = one per 500 frames, 1 to 1000
  int cpus_per_task = 1;                        // --cpus-per-task of each task
  std::vector<std::string> sbatch_options;      // passed to every sbatch call as given
  bool wait = false;                            // follow the jobs until the merge ends
  Progress progress;                            // with wait: frames built, over all tasks
  std::chrono::milliseconds poll_interval{1000};
};

struct SlurmSubmission {
  std::vector<std::string> jobs;                // Slurm job ids: build, merge[, index, index join]
  std::size_t tasks = 0;
  double seconds = 0;                           // with wait: from submission to the merge's end
};

// Throws InputError, before writing anything, if sbatch is not on the PATH, and if sbatch refuses
// a job (with its message). With wait, throws Error naming the logs if a job of the chain fails,
// after cancelling the jobs after it.
SlurmSubmission submit_library_build(const SlurmSubmitOptions& options);

}  // namespace celkit::pipeline
