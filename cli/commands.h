#pragma once
// One function per subcommand file: each adds its subcommand (options, help, and the callback
// that runs it) to the celkit app. Callbacks throw celkit::Error; main.cpp turns that into
// `celkit: error: ...` and the exit code.
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

namespace celkit::cli {

void add_segment_command(CLI::App& app);
void add_library_command(CLI::App& app);
void add_resequence_command(CLI::App& app);
void add_contour_command(CLI::App& app);
void add_inbetween_command(CLI::App& app);
void add_vectorize_command(CLI::App& app);
void add_tween_command(CLI::App& app);
void add_skeleton_command(CLI::App& app);
void add_calm_command(CLI::App& app);
void add_calm_eval(CLI::App& eval);  // `eval calm`, beside calm_command.cpp's command
void add_library_repair(CLI::App& library);  // `library repair` and `eval repair`: repair_command.cpp
void add_repair_eval(CLI::App& eval);
void add_library_scale(CLI::App& library);  // `library merge` and `library submit`: submit_command.cpp
void add_eval_command(CLI::App& app);
void add_demo_command(CLI::App& app, const std::string& default_data_dir);

// A subcommand of `parent` whose options fill one Arguments and whose callback runs `run` on
// them. Returns the subcommand, to declare its options on, and the Arguments they fill.
template <class Arguments, class Run>
std::pair<CLI::App*, Arguments*> add_command(CLI::App& parent, const std::string& name, const std::string& about,
                                             Run run) {
  CLI::App* command = parent.add_subcommand(name, about);
  auto arguments = std::make_shared<Arguments>();
  command->callback([arguments, run] { run(*arguments); });
  return {command, arguments.get()};
}

}  // namespace celkit::cli
