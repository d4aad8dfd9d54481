#pragma once
// `celkit library repair`: damaged frames of a library remade from their good neighbours (de
// Juan & Bodenheimer Sec. 1: "restoring damaged sequences"). Each frame to repair is the raster
// inbetween (raster_inbetween.h) of the nearest good frame before it and the nearest good frame
// after it in the sequence, at t = its place between them; with a good frame on one side only,
// it is that frame held. Frames in one hole share one fit of their two keys.
//
// OUT is a library again: OUT/masks, OUT/cutouts (every frame; the good ones copied), a
// manifest.json whose repaired records say method "repair", OUT/repair.json (per frame what it
// was remade from: {"stem", "a", "b", "t"} or {"stem", "held"}) and OUT/contact_sheet.png (each
// repaired frame before and after).
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <celkit/core/progress.h>
#include <celkit/pipeline/character_library.h>
#include <celkit/pipeline/raster_inbetween.h>

namespace celkit::pipeline {

struct RepairOptions {
  std::filesystem::path library, output;
  std::vector<std::string> frames;  // stems to remake; empty = the flagged ones (is_damaged)
  RasterInbetweenOptions inbetween;
  Progress progress;                // one unit per frame remade
};

// What a frame is remade from: the inbetween of library frames a and b at t, or (b < 0) a held.
struct RepairSource {
  int frame = 0;
  int a = -1, b = -1;
  double t = 0;
};

struct RepairedFrame {
  RepairSource source;
  cv::Mat rgba;  // straight RGBA at the library's depth
};

// Failed, empty, area_jump or low_confidence: what `repair` remakes by default.
bool is_damaged(const FrameRecord& record);

// For each of `damaged` (library frame indices), its source: the nearest frames before and after
// that are neither damaged nor unusable. Throws InputError if a frame has no good frame at all.
std::vector<RepairSource> repair_sources(const CharacterLibrary& library, const std::vector<int>& damaged);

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
