#pragma once
// Console output plus each benchmark's median in milliseconds, keyed "function/args", for the
// ratios a benchmark prints at the end (the machine is shared: medians and ratios, not means).
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

class MedianReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median_ms;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs)
      if (run.aggregate_name == "median")
        median_ms[run.run_name.function_name + (run.run_name.args.empty() ? "" : "/" + run.run_name.args)] =
            run.GetAdjustedRealTime() * benchmark::GetTimeUnitMultiplier(benchmark::kMillisecond) /
            benchmark::GetTimeUnitMultiplier(run.time_unit);
    ConsoleReporter::ReportRuns(runs);
  }
};
