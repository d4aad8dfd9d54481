#pragma once
// `celkit tween`: two vector keys (stroke-graph JSON, SVG centrelines or raster scans) to vector
// inbetweens along natural arcs (BetweenIT Sec. 3-4).
#include <filesystem>
#include <string>
#include <vector>

#include <celkit/tween/stroke_tween.h>

namespace celkit::pipeline {

struct TweenJobOptions {
  std::filesystem::path key_a, key_b;
  std::filesystem::path edits;   // optional edits JSON (tween/tween_edits.h)
  // Skeletal interpolation (tween/skeleton.h): key A's skeleton, and key B's (else fitted).
  std::filesystem::path skeleton_a, skeleton_b;
  std::string timing;            // empty: the edits' timing, else even:3
  std::filesystem::path output;
  tween::TweenOptions tween;
};

struct TweenJobSummary {
  std::vector<double> ts;
  std::size_t strokes_a = 0, strokes_b = 0, matched = 0;
  int traversals = 0;
  double match_seconds = 0, tween_seconds = 0;
  std::filesystem::path sheet;
};

// Writes into `output`, every file atomically:
//   tween_NN.json / .svg / .png   the inbetween at t_NN: stroke graph, variable-width SVG, and
//                                 dark lines on white at the keys' size
//   key_a.json, key_b.json        the keys as stroke graphs (vectorized if they were scans)
//   onion.png                     keys (blue, red) and inbetweens (grey) over one another, with
//                                 the vertex trajectories in green (BetweenIT Fig. 7, right); with
//                                 a skeleton also the skeletons of the keys and inbetweens, and
//                                 key A's vertices in the colour of the bone each is attached to
//   skeleton_b.json               with a skeleton: key B's, as given or as fitted (to correct)
//   manifest.json                 inputs, timing, matching figures (with the keys' global motion,
//                                 A -> B as a 2x3 matrix), outputs (path, kind, t); with a
//                                 skeleton its two keys' skeletons, whether B's was fitted, and
//                                 per matched stroke of A its vertices' bones (runs of vertices)
// Throws InputError for bad input (naming the file).
TweenJobSummary run_tween_job(const TweenJobOptions& options);

}  // namespace celkit::pipeline
