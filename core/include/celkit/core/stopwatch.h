#pragma once
// Wall-clock seconds, for the timings the jobs report in their summaries and manifests.
#include <chrono>

namespace celkit {

using SteadyClock = std::chrono::steady_clock;

inline double seconds_since(SteadyClock::time_point start) {
  return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

}  // namespace celkit
