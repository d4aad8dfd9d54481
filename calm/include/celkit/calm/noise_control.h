#pragma once
// Temporal noise control for sketchy animation (Noris et al. Sec. 3.1-3.2), the two passes:
//  1. a noise-free sequence: representative frames (uniform sampling with a window w, or the
//     keyframes the user names; the first and last frame always) are inbetweened with
//     Algorithm 1 (create_inbetweens.h), the frames between them replaced by the inbetweens at
//     evenly divided times (or eased, the timing control of Sec. 3.2);
//  2. each input frame interpolated with its noise-free counterpart by the same algorithm, at
//     the reduction asked for: 0 is the input, 1 the noise-free frame.
// The representative frames' noise-free counterparts are the frames centred on their boil
// (boil_centring.h), or, with centring off, the frames themselves, kept as drawn at every
// reduction.
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include <celkit/calm/create_inbetweens.h>
#include <celkit/core/progress.h>
#include <celkit/core/stroke_graph.h>

namespace celkit::calm {

struct SamplingOptions {
  int window = 7;         // uniform sampling: every w-th frame is representative (the paper: 7)
  std::vector<int> keys;  // or these frame indices (0-based), when given
};

// The representative frames' indices, increasing, the first (0) and last always among them.
// Throws InputError if the window is under 1 or longer than the sequence, or a key is outside it.
std::vector<int> representative_frames(int frame_count, const SamplingOptions& sampling);

enum class Timing {
  even,         // the paper's uniform division of time inside each interval
  slow_in_out,  // eased out of and into the representative frames
};

struct CalmOptions {
  SamplingOptions sampling;
  Timing timing = Timing::even;
  InbetweenOptions inbetween;
  // User pins for the motion between two consecutive representative frames (by index, in
  // order), where the registration went astray (Sec. 3.3.1).
  std::map<std::pair<int, int>, std::vector<MotionPin>> pins;
  // celkit's addition to Sec. 3.2 (boil_centring.h): each representative frame is first centred
  // on its boil over the frames within this many of it. 0 keeps them as drawn, as the paper
  // does. The default reaches the neighbouring representative frames of the paper's window.
  int centring_radius = 7;
};

class NoiseControl {
 public:
  // Runs both passes' set-up: pass 1 in full, and pass 2's motion and matching per frame, so
  // that any reduction is then a cheap evaluation. `progress` counts the frames. Throws
  // InputError for frames of different sizes, a sampling that does not fit them, or pins
  // between frames that are not consecutive representative frames.
  NoiseControl(std::vector<StrokeGraph> frames, const CalmOptions& options = {}, const Progress& progress = {});

  std::size_t size() const { return input_.size(); }
  const std::vector<int>& representatives() const { return representatives_; }
  const StrokeGraph& noise_free(std::size_t frame) const { return noise_free_.at(frame); }

  // The frame at `reduction` in [0, 1]. Throws InputError outside it.
  StrokeGraph at(std::size_t frame, double reduction) const;

 private:
  std::vector<StrokeGraph> input_, noise_free_;
  std::vector<int> representatives_;
  std::vector<std::optional<CreateInbetweens>> second_pass_;  // empty for kept representative frames
};

}  // namespace celkit::calm
