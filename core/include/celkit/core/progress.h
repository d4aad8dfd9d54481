#pragma once
// Progress and cancellation as a small callback struct (STYLE.md 11): no terminal or GUI type
// reaches the algorithms. Both callbacks may be empty; both may be called from worker threads.
#include <cstddef>
#include <functional>

namespace celkit {

struct Progress {
  // Called with (units done, units in all) after each unit of work.
  std::function<void(std::size_t done, std::size_t total)> report;
  // Polled between units; returning true stops the work early (already finished units stay).
  std::function<bool()> cancelled;

  void operator()(std::size_t done, std::size_t total) const {
    if (report) report(done, total);
  }
  bool stop_requested() const { return cancelled && cancelled(); }
};

}  // namespace celkit
