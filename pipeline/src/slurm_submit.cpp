#include <celkit/pipeline/slurm_submit.h>

#include <algorithm>
#include <optional>
#include <sstream>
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
using nlohmann::json;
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

// A job of the chain: an array whose task I runs `command --shard I/N`, or one run of `command`.
struct Stage {
  std::string name;                  // script and log names
  std::vector<std::string> command;
  bool array = false;
};

std::vector<Stage> stages(const SlurmSubmitOptions& o, const fs::path& slurm) {
  std::vector<std::string> build = o.build_command;
  build.insert(build.end(), {"--frames-from", (slurm / "frames.txt").string()});
  std::vector<Stage> chain = {{"build", build, true}, {"merge", o.merge_command, false}};
  if (!o.index_command.empty()) {
    chain.push_back({"index", o.index_command, true});
    chain.push_back({"index-join", o.index_command, false});
  }
  return chain;
}

std::string script(const Stage& stage, const SlurmSubmitOptions& o, const fs::path& slurm, std::size_t tasks) {
  const std::string n = std::to_string(tasks);
  std::string text = "#!/bin/sh\n# celkit library submit: ";
  text += stage.array ? "task I of this array runs shard I/" + n + " of the library's " + stage.name + ".\n"
                      : "the library's " + stage.name + ", once the job before it has succeeded.\n";
  text += "#SBATCH --job-name=celkit-" + stage.name + "\n";
  if (stage.array) text += "#SBATCH --array=0-" + std::to_string(tasks - 1) + "\n";
  if (stage.array) text += "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n";
  text += "#SBATCH --chdir=" + fs::current_path().string() + "\n";
  text += "#SBATCH --output=" + (slurm / "logs" / (stage.name + (stage.array ? "-%A_%a.out" : "-%j.out"))).string() + "\n";
  text += command_line(stage.command);
  if (stage.array) text += " --shard \"$SLURM_ARRAY_TASK_ID/" + n + "\"";
  return text + "\n";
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

// The first job of the chain that ended badly, with its state, if any.
std::optional<std::pair<std::size_t, std::string>> failed_job(const std::vector<std::string>& jobs) {
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const ProgramResult r = run_program({"scontrol", "show", "job", "-o", jobs[k]});
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) {  // one line per array task
      const std::string state = job_field(" " + line, "JobState");
      if (!state.empty() && state != "COMPLETED" && state != "PENDING" && state != "RUNNING" && state != "CONFIGURING" &&
          state != "COMPLETING")
        return std::pair{k, state};
    }
  }
  return std::nullopt;
}

// Follows the chain until its last job leaves the queue; throws if a job of it fails.
void follow(const SlurmSubmitOptions& o, const SlurmSubmission& s, const std::vector<Stage>& chain, const fs::path& slurm) {
  const std::string logs = (slurm / "logs").string(), last = s.jobs.back();
  const auto fail = [&](std::size_t k, const std::string& state) {
    for (std::size_t later = k + 1; later < s.jobs.size(); ++later) run_program({"scancel", s.jobs[later]});
    throw Error("Slurm job " + s.jobs[k] + " (the " + chain[k].name + ") ended " + state +
                (k + 1 < s.jobs.size() ? ", so the jobs after it were cancelled" : "") + "; see " + logs + "/" +
                chain[k].name + "-" + s.jobs[k] + (chain[k].array ? "_*" : "") +
                ".out and rerun the submit (finished frames are kept)");
  };
  for (;;) {
    o.progress(std::min(frames_done(o.output, s.tasks), o.frames.size()), o.frames.size());
    const ProgramResult r = run_program({"scontrol", "show", "job", "-o", last});
    const std::string state = job_field(" " + r.out, "JobState"), reason = job_field(" " + r.out, "Reason");
    if (state == "COMPLETED") return;
    if (r.exit_code != 0 || state.empty()) {
      // Slurm has forgotten the job (MinJobAge): the manifest tells whether the merge ran.
      if (fs::exists(o.output / "manifest.json") && frames_done(o.output, s.tasks) == o.frames.size()) return;
      throw Error("Slurm job " + last + " is unknown to scontrol; the logs are in " + logs);
    }
    if (reason == "DependencyNeverSatisfied") {
      const auto failed = failed_job(s.jobs);
      fail(failed ? failed->first : s.jobs.size() - 2, failed ? failed->second : "badly");
    }
    if (state != "PENDING" && state != "RUNNING" && state != "CONFIGURING" && state != "COMPLETING")
      fail(s.jobs.size() - 1, state);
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
  const std::vector<Stage> chain = stages(o, slurm);
  {
    const OutputLock lock(o.output);  // no other run is writing OUTDIR while the scripts are written
    std::string list;
    for (const fs::path& f : o.frames) list += f.string() + "\n";
    write_text_atomically(slurm / "frames.txt", list);
    for (const Stage& stage : chain) write_text_atomically(slurm / (stage.name + ".sbatch"), script(stage, o, slurm, s.tasks));
    fs::create_directories(slurm / "logs");
  }
  const auto start = SteadyClock::now();
  json submitted = json::array();
  for (const Stage& stage : chain) {
    std::vector<std::string> sbatch = {"sbatch", "--parsable"};
    if (!s.jobs.empty()) sbatch.push_back("--dependency=afterok:" + s.jobs.back());
    sbatch.insert(sbatch.end(), o.sbatch_options.begin(), o.sbatch_options.end());
    sbatch.push_back((slurm / (stage.name + ".sbatch")).string());
    try {
      s.jobs.push_back(submit(sbatch));
    } catch (const Error&) {
      for (const std::string& job : s.jobs) run_program({"scancel", job});  // no chain left half-submitted
      throw;
    }
    submitted.push_back({{"stage", stage.name}, {"job", s.jobs.back()}, {"sbatch", sbatch}});
  }
  write_json(slurm / "jobs.json", {{"tasks", s.tasks}, {"frames", o.frames.size()}, {"jobs", submitted}});
  if (o.wait) follow(o, s, chain, slurm);
  s.seconds = seconds_since(start);
  return s;
}

}  // namespace celkit::pipeline
