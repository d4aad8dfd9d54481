#pragma once
// Scoring a line-art inbetween against the drawing held out between the keys, as AnimeInbet
// does (its utils/chamfer_distance.py): ink is grey below 0.99 of white; the mean over all
// pixels of true ink times the distance to the nearest predicted ink, and of predicted ink times
// the distance to the nearest true ink, each divided by the image diagonal, the two averaged and
// reported times 1e5.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <opencv2/core/mat.hpp>

namespace celkit::pipeline {

// Both images line art of one size (any celkit image; grey is the mean of the colour channels).
// An empty prediction or truth scores as if every pixel were a diagonal away. Throws InputError
// if the sizes differ.
double animeinbet_chamfer(const cv::Mat& predicted, const cv::Mat& truth);

// celkit's inbetween of two keys (any form read_tween_key takes) at t, and in the same run the
// baselines: linear vertex trajectories on the same correspondence, the cross-dissolve of the key
// rasters (the scans, or the vector keys drawn), the nearest key; each scored against `truth`.
// Given key A's skeleton (and key B's, else fitted), skeletal interpolation too, on the same
// correspondence. Kort's matcher with Coons patches and with linear paths on its own
// correspondence (kort/), the edits' Kort guidance applied.
struct TweenComparison {
  std::filesystem::path key_a, key_b, truth;
  double t = 0.5;
  std::size_t strokes_a = 0, strokes_b = 0, matched = 0;
  double celkit = 0, linear = 0, dissolve = 0, nearest = 0;  // animeinbet_chamfer
  std::optional<double> skeletal;                           // with a skeleton
  bool betweenit = false;                                   // celkit and linear were measured
  std::optional<double> kort_coons, kort_linear;            // with Kort's matcher
  std::optional<double> kort_skeletal;                      // ... and a skeleton
  std::size_t kort_matched = 0;                             // strokes of A whose chain is matched
  // When both keys are scans: each method's inbetween drawn with the scans' ink (core/key_ink.h),
  // by the method's row name.
  std::map<std::string, double> key_ink;

  // The methods with their distances, celkit's first: the rows of every report ("betweenit +
  // spiral", "betweenit + linear", "kort + coons", "kort + linear", "kort + skeletal", then the
  // baselines).
  std::vector<std::pair<std::string, double>> methods() const;
};
// Which matchers run: BetweenIT's (spirals, linear), Kort's (coons, linear), or both.
struct TweenMethods {
  bool betweenit = true, kort = true;
  std::uint64_t seed = 1;                   // Kort's Metropolis runs
  std::optional<double> translation_unit;   // Kort's, of the canvas diagonal (default: the shot's)
};
TweenComparison compare_tween(const std::filesystem::path& key_a, const std::filesystem::path& key_b,
                              const std::filesystem::path& truth, double t, const std::filesystem::path& edits = {},
                              const std::filesystem::path& skeleton_a = {}, const std::filesystem::path& skeleton_b = {},
                              const TweenMethods& methods = {});

// {"key_a", "key_b", "truth", "t", "strokes_a", "strokes_b", "matched",
//  "methods": [{"method", "chamfer_x1e5", "key_ink_chamfer_x1e5" (from scans)}]}
nlohmann::json to_json(const TweenComparison& comparison);

}  // namespace celkit::pipeline
