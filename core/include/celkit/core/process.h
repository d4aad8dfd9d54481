#pragma once
// Running another program and reading what it prints: the Slurm client commands (sbatch,
// scontrol) that `celkit library submit` drives. No shell is involved, so arguments reach the
// program exactly as given.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace celkit {

struct ProgramResult {
  int exit_code = -1;      // the program's exit status; 128 + N if signal N ended it
  std::string out, err;    // everything it wrote to stdout and stderr
};

// The first executable `name` in the folders of $PATH, if any.
std::optional<std::filesystem::path> find_on_path(const std::string& name);

// Runs argv[0] (looked up on $PATH) with the arguments, stdin closed, and waits for it. Throws
// InputError naming the program if it cannot be started.
ProgramResult run_program(const std::vector<std::string>& argv);

}  // namespace celkit
