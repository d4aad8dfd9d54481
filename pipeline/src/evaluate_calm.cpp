#include <celkit/pipeline/evaluate_calm.h>

#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>
#include <celkit/core/image_io.h>
#include <celkit/core/stopwatch.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/pipeline/calm_baselines.h>
#include <celkit/pipeline/calm_job.h>
#include <celkit/pipeline/evaluate_tween.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

constexpr double kReductions[] = {0.0, 0.25, 0.5, 0.75, 1.0};

// CV_8U grey line art of any celkit image.
cv::Mat grey_8u(const cv::Mat& image) {
  cv::Mat out;
  line_art_grey(image).convertTo(out, CV_8U, 255.0);
  return out;
}

CalmScore score(const std::string& method, double reduction, const std::vector<cv::Mat>& drawn,
                const std::vector<cv::Mat>& truth) {
  CalmScore s{method, reduction, 0, 0};
  std::vector<double> noise(drawn.size(), 0), fidelity(drawn.size(), 0);
  tbb::parallel_for(std::size_t{0}, drawn.size(), [&](std::size_t i) {
    fidelity[i] = animeinbet_chamfer(drawn[i], truth[i]);
    if (i > 0) noise[i] = animeinbet_chamfer(drawn[i], drawn[i - 1]);
  });
  for (std::size_t i = 0; i < drawn.size(); ++i) s.noise += noise[i] / (drawn.size() - 1), s.fidelity += fidelity[i] / drawn.size();
  return s;
}

std::vector<cv::Mat> drawn(const std::vector<StrokeGraph>& frames) {
  std::vector<cv::Mat> out(frames.size());
  tbb::parallel_for(std::size_t{0}, frames.size(), [&](std::size_t i) { out[i] = render_line_art(frames[i]); });
  return out;
}

}  // namespace

CalmComparison compare_calm(const std::vector<fs::path>& inputs, const fs::path& truth_dir,
                            const calm::CalmOptions& options, const Progress& progress) {
  std::vector<fs::path> paths;
  const std::vector<StrokeGraph> frames = read_calm_frames(inputs, &paths, progress);
  if (frames.size() < 2) throw InputError("eval calm: a sequence needs two frames at least");
  std::vector<cv::Mat> truth, input;
  for (const fs::path& p : paths) {
    fs::path t = truth_dir / p.filename();
    if (!fs::is_regular_file(t)) t = truth_dir / (p.stem().string() + ".png");
    if (!fs::is_regular_file(t)) throw InputError(truth_dir.string() + ": no clean frame for " + p.filename().string());
    truth.push_back(grey_8u(read_image(t)));
    if (truth.back().cols != frames[0].width || truth.back().rows != frames[0].height)
      throw InputError(t.string() + ": the clean frame's size differs from its sketchy frame's");
    input.push_back(has_image_extension(p) ? grey_8u(read_image(p)) : render_line_art(frames[input.size()]));
  }
  CalmComparison c;
  c.frames = frames.size();
  for (std::size_t i = 1; i < truth.size(); ++i) c.truth_noise += animeinbet_chamfer(truth[i], truth[i - 1]) / (truth.size() - 1);
  c.scores.push_back(score("input", -1, input, truth));
  const auto start = SteadyClock::now();
  const calm::NoiseControl control(frames, options, progress);
  for (double r : kReductions) {
    std::vector<StrokeGraph> out(frames.size());
    tbb::parallel_for(std::size_t{0}, frames.size(), [&](std::size_t i) { out[i] = control.at(i, r); });
    if (r == kReductions[0]) c.calm_seconds_per_frame = seconds_since(start) / frames.size();
    c.scores.push_back(score("celkit", r, drawn(out), truth));
  }
  c.scores.push_back(score("neighbourhood averaging", -1, drawn(neighbourhood_averaging(frames)), truth));
  const int window = options.sampling.keys.empty() ? options.sampling.window : 7;
  c.scores.push_back(score("temporal median (w=" + std::to_string(window) + ")", -1, temporal_median(input, window), truth));
  return c;
}

nlohmann::json to_json(const CalmComparison& c) {
  nlohmann::json methods = nlohmann::json::array();
  for (const CalmScore& s : c.scores) {
    nlohmann::json m = {{"method", s.method}, {"noise", s.noise}, {"fidelity", s.fidelity}};
    if (s.reduction >= 0) m["reduction"] = s.reduction;
    methods.push_back(m);
  }
  return {{"frames", c.frames}, {"truth_noise", c.truth_noise}, {"seconds_per_frame", c.calm_seconds_per_frame},
          {"methods", methods}};
}

}  // namespace celkit::pipeline
