#pragma once
// `celkit tween`: two vector keys (stroke-graph JSON, SVG centrelines or raster scans) to vector
// inbetweens along natural arcs (BetweenIT Sec. 3-4).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <celkit/kort/kort_tween.h>
#include <celkit/tween/stroke_tween.h>
#include <celkit/tween/tween_edits.h>

namespace celkit::pipeline {

// The matcher and the path model, picked per shot: BetweenIT's correspondence tracing with its
// spirals (the default), or Kort's chain matcher with Coons patches between its animation
// paths; linear trajectories on either's correspondence are the baseline.
enum class Matcher { betweenit, kort };
enum class PathModel { spiral, coons, linear };

// Throws InputError for a pair that does not go together (spirals need BetweenIT's node graph,
// Coons patches Kort's animation paths).
void check_matcher_paths(Matcher matcher, PathModel paths);
PathModel default_paths(Matcher matcher);

struct TweenJobOptions {
  std::filesystem::path key_a, key_b;
  std::filesystem::path edits;   // optional edits JSON (tween/tween_edits.h)
  // Skeletal interpolation (tween/skeleton.h): key A's skeleton, and key B's (else fitted).
  std::filesystem::path skeleton_a, skeleton_b;
  std::string timing;            // empty: the edits' timing, else even:3
  std::filesystem::path output;
  tween::TweenOptions tween;     // BetweenIT's (tween.linear is --paths linear)
  Matcher matcher = Matcher::betweenit;
  std::optional<PathModel> paths;  // unset: the matcher's own (spiral for BetweenIT, coons for Kort)
  kort::KortTweenOptions kort;   // Kort's (kort.linear is --paths linear); the edits' groups,
                                 // rules_off, paths and remove_paths are added to it
  bool draw_strokes = false;     // the PNGs drawn from the strokes even when both keys are scans
};

// Kort's options with the edits' guidance in them (named after `edits_path` in errors).
kort::KortTweenOptions kort_options(kort::KortTweenOptions base, const tween::TweenEdits& edits,
                                    const std::filesystem::path& edits_path);

struct TweenJobSummary {
  std::vector<double> ts;
  std::size_t strokes_a = 0, strokes_b = 0, matched = 0;
  int traversals = 0;
  double match_seconds = 0, tween_seconds = 0;
  std::filesystem::path sheet;
};

// Writes into `output`, every file atomically:
//   tween_NN.json / .svg / .png   the inbetween at t_NN: stroke graph, variable-width SVG, and
//                                 dark lines on white at the keys' size - when both keys are
//                                 scans, drawn with their ink (core/key_ink.h), else (or with
//                                 draw_strokes) its strokes drawn as the keys look; the PNG's
//                                 record says which
//                                 ("drawn_with": "scans' ink" or "strokes")
//   key_a.json, key_b.json        the keys as stroke graphs (vectorized if they were scans)
//   onion.png                     keys (blue, red) and inbetweens (grey) over one another, with
//                                 the vertex trajectories in green (BetweenIT Fig. 7, right); with
//                                 a skeleton also the skeletons of the keys and inbetweens, and
//                                 key A's vertices in the colour of the bone each is attached to
//   skeleton_b.json               with a skeleton: key B's, as given or as fitted (to correct)
//   manifest.json                 inputs, timing, matching figures (with the keys' global motion,
//                                 A -> B as a 2x3 matrix), outputs (path, kind, t); with a
//                                 skeleton its two keys' skeletons, whether B's was fitted, and
//                                 per matched stroke of A its vertices' bones (runs of vertices);
//                                 with Kort's matcher its chains (strokes, closed, contour), the
//                                 chain matches with their animation paths and costs, and the
//                                 Metropolis assignment against the Hungarian algorithm
// Throws InputError for bad input (naming the file).
TweenJobSummary run_tween_job(const TweenJobOptions& options);

}  // namespace celkit::pipeline
