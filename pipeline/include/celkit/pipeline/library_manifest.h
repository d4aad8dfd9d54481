#pragma once
// The library manifest (README, "Formats"): OUTDIR/manifest.json, one record per frame, the
// settings the library was built with (so a rerun can tell what is already done), and the list
// of every file written. It is rewritten atomically as frames finish, so a killed build resumes.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace celkit::pipeline {

// Flags a frame can carry: the frames a user should look at before using them.
inline constexpr const char* kFlagEmpty = "empty";                      // nothing found
inline constexpr const char* kFlagTouchesBorder = "touches_border";     // mask reaches the frame edge
inline constexpr const char* kFlagLargeRegionRemoved = "large_region_removed";  // a big region was dropped
inline constexpr const char* kFlagAreaJump = "area_jump";               // area differs from its neighbours
inline constexpr const char* kFlagSizeDiffers = "size_differs";         // not the sequence's frame size
inline constexpr const char* kFlagFailed = "failed";                    // unreadable or unusable; see error
inline constexpr const char* kFlagLowConfidence = "low_confidence";     // clean-up redid much of the mask

struct FrameRecord {
  std::string input;            // the frame as given
  std::uintmax_t input_bytes = 0;
  std::int64_t input_mtime = 0; // nanoseconds since the epoch
  std::string mask, cutout;     // relative to OUTDIR; empty if failed
  int width = 0, height = 0;
  long area = 0;                // pixels of the final mask
  int bbox[4] = {0, 0, 0, 0};   // x, y, width, height (pixels, y down)
  double centroid[2] = {0, 0};  // x, y
  int regions_found = 0, regions_dropped = 0;
  long dropped_area = 0, largest_dropped_area = 0;
  int holes_filled = 0, holes_kept = 0;
  long filled_area = 0;
  long closed_area = 0;         // paper the line-art cut gave to the character (line-art only)
  double confidence = 1;        // segment::SegmentReport::confidence()
  std::string method;           // the segmentation method that made the mask (segmenter.h)
  std::vector<std::string> flags;
  std::string error;            // why the frame failed, if it did

  bool failed() const { return !error.empty(); }
};

struct LibraryManifest {
  std::string settings;         // canonical JSON text of the build settings
  std::vector<FrameRecord> frames;
};

nlohmann::json to_json(const FrameRecord& record);
FrameRecord frame_record_from_json(const nlohmann::json& doc);

// Writes OUTDIR/manifest.json atomically; `extra_outputs` (relative paths) are listed too.
void write_manifest(const std::filesystem::path& outdir, const LibraryManifest& manifest,
                    const std::vector<std::string>& extra_outputs = {});
// Reads OUTDIR/manifest.json if there is one. Throws InputError if it exists but is unreadable.
std::optional<LibraryManifest> read_manifest(const std::filesystem::path& outdir);

}  // namespace celkit::pipeline
