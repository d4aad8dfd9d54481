#include <celkit/pipeline/train_job.h>

#include <celkit/core/stopwatch.h>

namespace celkit::pipeline {

TrainJobSummary run_train_job(const TrainJobOptions& o) {
  const auto start = SteadyClock::now();
  TrainJobSummary summary{segment::train_model(o.frames, o.train), 0};
  summary.seconds = seconds_since(start);
  summary.auto_method = segment::auto_method(summary.model);
  segment::save_model(o.output, summary.model);
  return summary;
}

}  // namespace celkit::pipeline
