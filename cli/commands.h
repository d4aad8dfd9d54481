#pragma once
// One function per subcommand file: each adds its subcommand (options, help, and the callback
// that runs it) to the celkit app. Callbacks throw celkit::Error; main.cpp turns that into
// `celkit: error: ...` and the exit code.
#include <string>

namespace CLI {
class App;
}

namespace celkit::cli {

void add_segment_command(CLI::App& app);
void add_library_command(CLI::App& app);
void add_contour_command(CLI::App& app);
void add_inbetween_command(CLI::App& app);
void add_vectorize_command(CLI::App& app);
void add_tween_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_demo_command(CLI::App& app, const std::string& default_data_dir);

}  // namespace celkit::cli
