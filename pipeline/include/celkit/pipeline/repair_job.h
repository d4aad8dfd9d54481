#pragma once
// `celkit library repair`: damaged frames of a library remade from their good neighbours (de
// Juan & Bodenheimer Sec. 1: "restoring damaged sequences"). Each frame to repair is the raster
// inbetween (raster_inbetween.h) of the nearest good frame before it and the nearest good frame
// after it in the sequence, at t = its place between them; with a good frame on one side only,
// it is that frame held. Frames in one hole share one fit of their two keys.
//
// A remade frame is then moved off its keys' gate weave (resequence/gate_weave.h) onto the line
// that the silhouettes of the good frames around the hole trace: of the weave window's nearest
// good frames on each side (its two keys among them), as many as the motion allows. The kid's
// scans weave by up to 2 px a frame, and the blend of two keys' weaves is what a plain inbetween
// inherits.
//
// OUT is a library again: OUT/masks, OUT/cutouts (every frame; the good ones copied), a
// manifest.json whose repaired records say method "repair", OUT/repair.json (per frame what it
// was remade from: {"stem", "a", "b", "t"} or {"stem", "held"}) and OUT/contact_sheet.png (each
// repaired frame before and after). repair.json's "weave_shift_px" is the move off the keys'
// weave, "weave_px" the scatter it was judged by, "weave_frames" the frames the line was fitted to.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <celkit/core/progress.h>
#include <celkit/pipeline/character_library.h>
#include <celkit/pipeline/raster_inbetween.h>
#include <celkit/resequence/gate_weave.h>

namespace celkit::pipeline {

// Up to sixteen good frames on each side, of which the line takes as many as its rule allows
// (resequence/gate_weave.h). The kid's five-frame holes at k = 6, 9, ..., 54 (17 holes, frame k
// scored against the clean frame): 22.80 dB on average, against 22.19 with four frames a side
// always and 22.85 with sixteen always.
constexpr int kWeaveWindow = 16;

struct RepairOptions {
  std::filesystem::path library, output;
  std::vector<std::string> frames;  // stems to remake; empty = the flagged ones (is_damaged)
  int weave_window = kWeaveWindow;  // good frames on each side the motion may be fitted to; 0 = no weave removal
  RasterInbetweenOptions inbetween;
  Progress progress;                // one unit per frame remade
};

// What a frame is remade from: the inbetween of library frames a and b at t, or (b < 0) a held.
struct RepairSource {
  int frame = 0;
  int a = -1, b = -1;
  double t = 0;
  std::vector<int> around;  // the good frames whose silhouettes fix the motion (a and b among them)
};

struct RepairedFrame {
  RepairSource source;
  cv::Mat rgba;                    // straight RGBA at the library's depth
  resequence::WeaveEstimate weave;  // the move off the keys' weave (zero when none is seen)
};

// Failed, empty, area_jump or low_confidence: what `repair` remakes by default.
bool is_damaged(const FrameRecord& record);

// For each of `damaged` (library frame indices), its source: the nearest frames before and after
// that are neither damaged nor unusable, and the `weave_window` nearest good frames on each side
// (none for a held frame, or with a window of 0). Throws InputError if a frame has no good frame.
std::vector<RepairSource> repair_sources(const CharacterLibrary& library, const std::vector<int>& damaged,
                                         int weave_window = kWeaveWindow);

// The frames remade (one fit per pair of keys, in parallel). Throws as RasterInbetween does.
std::vector<RepairedFrame> repair_frames(const CharacterLibrary& library, const std::vector<RepairSource>& sources,
                                         const RasterInbetweenOptions& options = {}, const Progress& progress = {});

struct RepairSummary {
  std::size_t repaired = 0, held = 0;
  double seconds = 0;
};

// Throws InputError (nothing written): a stem not in the library, OUT the library itself, nothing
// to repair, a frame with no good frame to remake it from.
RepairSummary run_repair_job(const RepairOptions& options);

}  // namespace celkit::pipeline
