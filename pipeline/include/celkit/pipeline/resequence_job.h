#pragma once
// `celkit resequence`: a new clip from a character library (de Juan & Bodenheimer Sec. 4, after
// their [dJB04]). The walk through the library's neighbour graph from a start frame through
// waypoints to an end frame (resequence/sequence_path.h); every jump above the threshold is a
// visual discontinuity, filled with raster inbetweens (raster_inbetween.h: contours + elastic
// registration, per layer) until no step of the output exceeds the threshold. A jump that cannot
// be filled (a fit that fails, or steps still too large after kMaxSubdivisions) is reported.
//
// OUT/frames/frame_NNNN.png  RGBA, the library's cutouts and the inbetweens
// OUT/sequence.json          per output frame its source ({"stem"} or {"a", "b", "t"}) and the
//                            jump in px from the previous output frame, measured on the output
// OUT/map.png                the Isomap embedding, the path over it, filled jumps marked
// OUT/contact_sheet.png, OUT/preview.gif (over grey or --background), OUT/manifest.json
#include <filesystem>
#include <string>
#include <vector>

#include <celkit/core/progress.h>
#include <celkit/pipeline/library_index.h>
#include <celkit/pipeline/raster_inbetween.h>

namespace celkit::pipeline {

inline constexpr int kMaxSubdivisions = 3;  // halvings of a filled jump's steps that still exceed the threshold

enum class FillMode { Auto, Count, None };

struct ResequenceOptions {
  std::filesystem::path library, output;
  std::string from, to;
  std::vector<std::string> via;
  int frames = 0;            // target length, inbetweens included; 0 = the smoothest walk
  double max_jump = 0;       // px; 0 = the library's default (library_index.h)
  FillMode fill = FillMode::Auto;
  int fill_count = 0;        // inbetweens per jump for FillMode::Count
  std::filesystem::path background;  // for the preview; empty = neutral grey
  int fps = 12;              // the preview's
  LibraryIndexOptions index;
  RasterInbetweenOptions inbetween;
  Progress progress;         // one unit per step of the walk filled with inbetweens
};

struct ResequenceSummary {
  std::size_t frames = 0, library_frames = 0, inbetweens = 0;
  std::size_t jumps = 0, filled = 0, unfilled = 0;  // steps above the threshold in the path
  double max_jump = 0;       // the threshold used, px
  double largest_step = 0;   // the largest jump measured on the output, px
  double index_seconds = 0, fill_seconds = 0, write_seconds = 0;
  std::vector<std::string> problems;  // one line per unfilled jump
};

// Throws InputError (one line, nothing written): a stem not in the library, an unusable endpoint
// or waypoint, no walk between them (naming the graph's components), a bad threshold.
ResequenceSummary run_resequence_job(const ResequenceOptions& options);

}  // namespace celkit::pipeline
