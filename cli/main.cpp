// celkit: parse, dispatch, catch, exit code (docs/ARCHITECTURE.md, "Errors and outputs": 2 = bad input, 1 = internal).
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include <celkit/core/error.h>

#include "commands.h"

#ifndef CELKIT_VERSION
#define CELKIT_VERSION "unknown"
#endif
#ifndef CELKIT_DATA_DIR
#define CELKIT_DATA_DIR "data"
#endif

int main(int argc, char** argv) {
  CLI::App app{"celkit: scanned cel animation to reusable material (character libraries, inbetweens, vector keys)",
               "celkit"};
  app.set_version_flag("--version", "celkit " CELKIT_VERSION);
  app.require_subcommand(1);
  celkit::cli::add_segment_command(app);
  celkit::cli::add_library_command(app);
  celkit::cli::add_resequence_command(app);
  celkit::cli::add_contour_command(app);
  celkit::cli::add_inbetween_command(app);
  celkit::cli::add_vectorize_command(app);
  celkit::cli::add_tween_command(app);
  celkit::cli::add_skeleton_command(app);
  celkit::cli::add_calm_command(app);
  celkit::cli::add_eval_command(app);
  celkit::cli::add_demo_command(app, CELKIT_DATA_DIR);
  try {
    app.parse(argc, argv);
    return 0;
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "celkit: error: %s (see celkit --help)\n", e.what());
    return 2;
  } catch (const celkit::InputError& e) {
    std::fprintf(stderr, "celkit: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "celkit: error: %s\n", e.what());
    return 1;
  }
}
