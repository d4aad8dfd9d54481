#include <celkit/calm/noise_control.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <set>
#include <string>

#include <opencv2/core.hpp>
#include <tbb/parallel_for.h>

#include <celkit/calm/boil_centring.h>
#include <celkit/core/error.h>

namespace celkit::calm {
namespace {

double interval_time(double u, Timing timing) {
  return timing == Timing::even ? u : 0.5 * (1 - std::cos(CV_PI * u));
}

}  // namespace

std::vector<int> representative_frames(int frame_count, const SamplingOptions& sampling) {
  if (frame_count < 1) throw InputError("calm: no frames");
  std::set<int> chosen{0, frame_count - 1};
  if (!sampling.keys.empty()) {
    for (int k : sampling.keys) {
      if (k < 0 || k >= frame_count)
        throw InputError("calm: key frame " + std::to_string(k) + " is not in the sequence of " +
                         std::to_string(frame_count) + " frames");
      chosen.insert(k);
    }
  } else {
    if (sampling.window < 1 || sampling.window >= frame_count)
      throw InputError("calm: a window of " + std::to_string(sampling.window) + " frames does not fit a sequence of " +
                       std::to_string(frame_count));
    for (int k = 0; k < frame_count; k += sampling.window) chosen.insert(k);
  }
  return {chosen.begin(), chosen.end()};
}

NoiseControl::NoiseControl(std::vector<StrokeGraph> frames, const CalmOptions& options, const Progress& progress)
    : input_(std::move(frames)) {
  for (std::size_t i = 0; i < input_.size(); ++i) {
    input_[i].validate();
    if (input_[i].width != input_[0].width || input_[i].height != input_[0].height)
      throw InputError("calm: frame " + std::to_string(i) + " is " + std::to_string(input_[i].width) + "x" +
                       std::to_string(input_[i].height) + ", frame 0 is " + std::to_string(input_[0].width) + "x" +
                       std::to_string(input_[0].height));
  }
  representatives_ = representative_frames(static_cast<int>(input_.size()), options.sampling);
  for (const auto& [frames, pins] : options.pins) {
    const auto at = std::find(representatives_.begin(), representatives_.end(), frames.first);
    if (at == representatives_.end() || at + 1 == representatives_.end() || *(at + 1) != frames.second)
      throw InputError("calm: pins between frames " + std::to_string(frames.first) + " and " +
                       std::to_string(frames.second) + ", which are not consecutive representative frames");
  }
  if (options.centring_radius < 0)
    throw InputError("calm: a centring radius of " + std::to_string(options.centring_radius) + " frames");
  noise_free_ = input_;
  second_pass_.resize(input_.size());
  const bool centring = options.centring_radius > 0;
  const std::size_t total = (centring ? representatives_.size() : 0) + (representatives_.size() - 1) + input_.size();
  std::atomic<std::size_t> done{0};
  const auto step = [&] { progress(++done, total); };
  if (centring)
    tbb::parallel_for(std::size_t{0}, representatives_.size(), [&](std::size_t k) {
      const int r = representatives_[k];
      noise_free_[r] = centre_on_boil(input_, r, options.centring_radius, options.inbetween.motion);
      step();
    });
  // Pass 1: each interval between representative frames inbetweened.
  tbb::parallel_for(std::size_t{0}, representatives_.size() - 1, [&](std::size_t k) {
    const int k0 = representatives_[k], k1 = representatives_[k + 1];
    if (k1 - k0 > 1) {
      InbetweenOptions pinned = options.inbetween;
      if (const auto it = options.pins.find({k0, k1}); it != options.pins.end()) pinned.motion.pins = it->second;
      const CreateInbetweens interval(noise_free_[k0], noise_free_[k1], pinned);
      for (int i = k0 + 1; i < k1; ++i)
        noise_free_[i] = interval.at(interval_time(static_cast<double>(i - k0) / (k1 - k0), options.timing));
    }
    step();
  });
  // Pass 2: each frame with its noise-free counterpart.
  const std::set<int> kept(representatives_.begin(), representatives_.end());
  tbb::parallel_for(std::size_t{0}, input_.size(), [&](std::size_t i) {
    if (centring || !kept.count(static_cast<int>(i)))
      second_pass_[i].emplace(input_[i], noise_free_[i], options.inbetween);
    step();
  });
}

StrokeGraph NoiseControl::at(std::size_t frame, double reduction) const {
  if (!(reduction >= 0 && reduction <= 1))
    throw InputError("calm: a reduction of " + std::to_string(reduction) + " is outside [0, 1]");
  if (frame >= input_.size()) throw InputError("calm: no frame " + std::to_string(frame));
  return second_pass_[frame] ? second_pass_[frame]->at(reduction) : input_[frame];
}

}  // namespace celkit::calm
