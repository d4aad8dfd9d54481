#pragma once
// Shared by the tests: where data/ is, fresh scratch folders, running the celkit binary.
#include <filesystem>
#include <string>
#include <vector>

namespace celkit::test {

// The repository's data/ folder.
inline std::filesystem::path data_dir() { return CELKIT_TEST_DATA_DIR; }

// A path under data/kid/, as a command-line argument.
inline std::string kid(const std::string& rest) { return (data_dir() / "kid" / rest).string(); }

// A new empty folder under the system temp folder, unique to this test and process. The folders
// are removed at the end of a run in which every test passed.
std::filesystem::path scratch_dir(const std::string& name);

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `celkit <arguments>` through the shell and captures its output.
CommandResult run_celkit(const std::string& arguments);

// Bad input's contract (docs/ARCHITECTURE.md, "Errors and outputs"): exit 2, one line `celkit: error: ...` that
// mentions `expect`, and `output` not created.
void expect_input_error(const CommandResult& result, const std::string& expect, const std::filesystem::path& output);

// Runs each (arguments, expected fault) and checks expect_input_error on it.
struct BadInput {
  std::string arguments, expect;
};
void expect_input_errors(const std::vector<BadInput>& cases, const std::filesystem::path& output);

// A character library of the kid's scanned frames 0, step, 2 step, ... up to 60, made from the
// true masks without segmenting: DIR/masks, DIR/cutouts (the scans, alpha the true mask) and
// DIR/manifest.json as `celkit library build` writes them. Returns DIR.
std::filesystem::path kid_truth_library(const std::filesystem::path& dir, int step);

}  // namespace celkit::test
