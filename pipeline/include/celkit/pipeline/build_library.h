#pragma once
// The character-library job (de Juan & Bodenheimer Sec. 3, docs/ARCHITECTURE.md, "Data flow"): scanned
// frames in; per frame a mask and an RGBA cutout, a manifest flagging the frames that want
// touch-up, and a contact sheet out.
//
// OUTDIR/masks/<stem>.png     8-bit, 255 = character
// OUTDIR/cutouts/<stem>.png   RGBA, the input's bit depth (8 or 16), straight alpha
//                             (.exr for float input)
// OUTDIR/manifest.json        library_manifest.h
// OUTDIR/contact_sheet.png    frames, mask overlays and cutouts of up to 12 frames
#include <chrono>
#include <filesystem>
#include <optional>
#include <vector>

#include <celkit/core/progress.h>
#include <celkit/pipeline/library_shards.h>
#include <celkit/segment/morphology.h>
#include <celkit/segment/segmenter.h>

namespace celkit::pipeline {

struct LibraryBuildOptions {
  std::filesystem::path model;                  // segmentation model JSON (celkit segment train)
  std::filesystem::path output;                 // OUTDIR, created if missing
  std::vector<std::filesystem::path> frames;    // in sequence order (flow and area checks use it)
  int jobs = 0;                                 // frames in parallel; 0 = hardware threads
  bool force = false;                           // redo frames already done in OUTDIR
  // Build only this shard's run of frames (library_shards.h), into its shard record; the
  // sequence flags, contact sheet and manifest wait for `merge_library`. `frames` stays the
  // whole list, so the flow of a shard's first and last frames sees their neighbours.
  std::optional<Shard> shard;
  segment::MorphologyOptions morphology;
  segment::Classification classification = segment::Classification::Tabulated;
  segment::Method method = segment::Method::Auto;  // line-art for line drawings, else exposure (README)
  segment::LineArtFillOptions line_art;         // the line-art method's fill and margin
  double min_confidence = 0.75;                 // flag a frame whose confidence is below this
                                                // (segment::SegmentReport::confidence)
  double area_jump = 0.2;                       // flag a frame whose area differs by more than
                                                // this fraction from its neighbours' median
  Progress progress;                            // one unit per frame (skipped ones included)
  // The manifest is rewritten as frames finish, at most this often (0: after every frame, before
  // its progress is reported), so a killed build resumes from it. On a long build the rewrites
  // are spaced further, to at least 20 times the last one's cost.
  std::chrono::milliseconds manifest_interval{500};
};

struct LibraryBuildSummary {
  std::size_t frames = 0, built = 0, skipped = 0, failed = 0;
  std::size_t flagged = 0;                      // frames with any flag but "failed"
  double seconds = 0;                           // wall time of the whole build
};

// Throws InputError for a missing model, an empty frame list, two frames with one file stem, or
// an OUTDIR built with other settings (unless force). A frame that cannot be read is recorded
// as failed in the manifest and the others go on; summary.failed counts them. A file that
// cannot be written (a full disk, a read-only folder) stops the build with InputError naming it,
// the manifest as last saved.
LibraryBuildSummary build_library(const LibraryBuildOptions& options);

}  // namespace celkit::pipeline
