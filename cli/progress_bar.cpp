#include "progress_bar.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <unistd.h>

namespace celkit::cli {

Progress terminal_progress(const std::string& label) {
  Progress progress;
  if (!::isatty(STDERR_FILENO)) return progress;
  const auto start = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  progress.report = [label, start](std::size_t done, std::size_t total) {
    constexpr int kWidth = 30;
    const double fraction = total ? static_cast<double>(done) / total : 1.0;
    const int filled = static_cast<int>(fraction * kWidth);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - *start).count();
    const double eta = done ? elapsed * (total - done) / done : 0.0;
    std::string bar(filled, '=');
    if (filled < kWidth) bar += '>' + std::string(kWidth - filled - 1, ' ');
    std::fprintf(stderr, "\r%s [%s] %zu/%zu  %.1f/s  ETA %.0fs ", label.c_str(), bar.c_str(), done, total,
                 elapsed > 0 ? done / elapsed : 0.0, eta);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
  return progress;
}

}  // namespace celkit::cli
