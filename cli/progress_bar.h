#pragma once
// A progress bar on stderr when it is a terminal; silent otherwise (scripts, CI, pipes).
#include <string>

#include <celkit/core/progress.h>

namespace celkit::cli {

// A Progress whose report() redraws "label [=====>    ] done/total  rate  ETA" on stderr.
Progress terminal_progress(const std::string& label);

}  // namespace celkit::cli
