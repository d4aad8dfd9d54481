#include <celkit/pipeline/slurm_submit.h>

#include <algorithm>
#include <thread>

#include <nlohmann/json.hpp>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>
#include <celkit/core/json_io.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/process.h>
#include <celkit/core/stopwatch.h>
#include <celkit/pipeline/library_shards.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kFramesPerTask = 500;
constexpr std::size_t kMaxTasks = 1000;

// One word for sh, whatever it holds.
std::string quoted(const std::string& word) {
  std::string q = "'";
  for (const char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string command_line(const std::vector<std::string>& words) {
  std::string line = "exec";
  for (const std::string& w : words) line += " " + quoted(w);
  return line;
}

std::string build_script(const SlurmSubmitOptions& o, const fs::path& slurm, std::size_t tasks) {
  std::vector<std::string> words = o.build_command;
  words.insert(words.end(), {"--frames-from", (slurm / "frames.txt").string()});
  return "#!/bin/sh\n"
         "# celkit library submit: task I of this array builds shard I/" + std::to_string(tasks) +
         " of the library (celkit library build --shard).\n"
         "#SBATCH --job-name=celkit-library\n"
         "#SBATCH --array=0-" + std::to_string(tasks - 1) + "\n"
         "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n"
         "#SBATCH --chdir=" + fs::current_path().string() + "\n"
         "#SBATCH --output=" + (slurm / "logs" / "build-%A_%a.out").string() + "\n" +
         command_line(words) + " --shard \"$SLURM_ARRAY_TASK_ID/" + std::to_string(tasks) + "\"\n";
}

std::string merge_script(const SlurmSubmitOptions& o, const fs::path& slurm) {
  return "#!/bin/sh\n"
         "# celkit library submit: joins the shards once every task of the array has succeeded.\n"
         "#SBATCH --job-name=celkit-merge\n"
         "#SBATCH --chdir=" + fs::current_path().string() + "\n"
         "#SBATCH --output=" + (slurm / "logs" / "merge-%j.out").string() + "\n" +
         command_line(o.merge_command) + "\n";
}

// sbatch --parsable prints "JOBID" or "JOBID;CLUSTER".
std::string submit(std::vector<std::string> argv) {
  const ProgramResult r = run_program(argv);
  const std::string id = r.out.substr(0, r.out.find_first_of(";\n"));
  if (r.exit_code != 0 || id.empty() || !std::all_of(id.begin(), id.end(), ::isdigit)) {
    std::string message = r.err.empty() ? r.out : r.err;
    message = message.substr(0, message.find('\n'));
    throw InputError(argv.back() + ": sbatch refused the job: " + (message.empty() ? "exit " + std::to_string(r.exit_code) : message));
  }
  return id;
}

// "KEY=VALUE" from `scontrol show job -o`, empty if absent.
std::string job_field(const std::string& line, const std::string& key) {
  const std::size_t at = line.find(" " + key + "=");
  if (at == std::string::npos) return {};
  const std::size_t begin = at + key.size() + 2;
  return line.substr(begin, line.find_first_of(" \n", begin) - begin);
}

std::size_t frames_done(const fs::path& outdir, std::size_t tasks) {
  std::size_t done = 0;
  for (std::size_t i = 0; i < tasks; ++i) {
    try {
      if (const std::optional<ShardRecord> r = read_shard_record(shard_folder(outdir, {i, tasks})))
        done += r->manifest.frames.size();
    } catch (const InputError&) {
      // Being rewritten at this moment is not possible (writes are atomic); a stale record is.
    }
  }
  return done;
}

// Follows the merge job until it leaves the queue; throws if it, or a task it waits for, fails.
void follow(const SlurmSubmitOptions& o, const SlurmSubmission& s, const fs::path& slurm) {
  const std::string logs = (slurm / "logs").string();
  for (;;) {
    o.progress(std::min(frames_done(o.output, s.tasks), o.frames.size()), o.frames.size());
    const ProgramResult r = run_program({"scontrol", "show", "job", "-o", s.merge_job});
    const std::string state = job_field(" " + r.out, "JobState"), reason = job_field(" " + r.out, "Reason");
    if (state == "COMPLETED") return;
    if (r.exit_code != 0 || state.empty()) {
      // Slurm has forgotten the job (MinJobAge): the manifest tells whether the merge ran.
      if (fs::exists(o.output / "manifest.json") && frames_done(o.output, s.tasks) == o.frames.size()) return;
      throw Error("Slurm job " + s.merge_job + " (the merge) is unknown to scontrol; its log is in " + logs);
    }
    if (reason == "DependencyNeverSatisfied") {
      run_program({"scancel", s.merge_job});
      throw Error("a task of Slurm array job " + s.build_job + " failed, so the merge was cancelled; see " + logs +
                  "/build-" + s.build_job + "_*.out and rerun the submit (finished frames are kept)");
    }
    if (state != "PENDING" && state != "RUNNING" && state != "CONFIGURING" && state != "COMPLETING")
      throw Error("Slurm job " + s.merge_job + " (the merge) ended " + state + "; see " + logs + "/merge-" +
                  s.merge_job + ".out");
    if (o.progress.stop_requested()) return;
    std::this_thread::sleep_for(o.poll_interval);
  }
}

}  // namespace

SlurmSubmission submit_library_build(const SlurmSubmitOptions& o) {
  if (!find_on_path("sbatch"))
    throw InputError("sbatch: not found on the PATH; library submit --slurm needs Slurm's client commands "
                     "(Debian package slurm-client) on a machine of the cluster");
  if (o.frames.empty()) throw InputError("no frames to build a library from");
  SlurmSubmission s;
  s.tasks = o.tasks ? std::min(o.tasks, o.frames.size())
                    : std::clamp<std::size_t>((o.frames.size() + kFramesPerTask - 1) / kFramesPerTask, 1, kMaxTasks);
  const fs::path slurm = fs::absolute(o.output).lexically_normal() / "slurm";
  {
    const OutputLock lock(o.output);  // no other run is writing OUTDIR while the scripts are written
    std::string list;
    for (const fs::path& f : o.frames) list += f.string() + "\n";
    write_text_atomically(slurm / "frames.txt", list);
    write_text_atomically(slurm / "build.sbatch", build_script(o, slurm, s.tasks));
    write_text_atomically(slurm / "merge.sbatch", merge_script(o, slurm));
    fs::create_directories(slurm / "logs");
  }
  const auto start = SteadyClock::now();
  std::vector<std::string> build = {"sbatch", "--parsable"}, merge = build;
  build.insert(build.end(), o.sbatch_options.begin(), o.sbatch_options.end());
  build.push_back((slurm / "build.sbatch").string());
  s.build_job = submit(build);
  merge.push_back("--dependency=afterok:" + s.build_job);
  merge.insert(merge.end(), o.sbatch_options.begin(), o.sbatch_options.end());
  merge.push_back((slurm / "merge.sbatch").string());
  s.merge_job = submit(merge);
  write_json(slurm / "jobs.json", {{"build_job", s.build_job},
                                   {"merge_job", s.merge_job},
                                   {"tasks", s.tasks},
                                   {"frames", o.frames.size()},
                                   {"build_sbatch", build},
                                   {"merge_sbatch", merge}});
  if (o.wait) follow(o, s, slurm);
  s.seconds = seconds_since(start);
  return s;
}

}  // namespace celkit::pipeline
