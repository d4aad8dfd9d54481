#pragma once
// The library build's last step, the one that needs the whole sequence (build_library.h): the
// flags that compare a frame with the others, the contact sheet, and the manifest. An unsharded
// build runs it when its frames are done; `celkit library merge` runs it on the shards' records
// (library_shards.h), which is why a merged library is byte-identical to an unsharded one.
#include <filesystem>

#include <celkit/pipeline/library_manifest.h>

namespace celkit::pipeline {

// Flags frames whose size is not the sequence's most common one (kFlagSizeDiffers) and frames
// whose area differs by more than `area_jump` of the median of up to two neighbours on each side
// (kFlagAreaJump). Earlier such flags are replaced. `frames` are in sequence order.
void flag_sequence(std::vector<FrameRecord>& frames, double area_jump);

// Flags the sequence, writes OUTDIR/contact_sheet.png (frame, mask overlay and cutout of up to 12
// frames spread over the sequence, if any frame is usable) and OUTDIR/manifest.json.
void finish_library(const std::filesystem::path& outdir, LibraryManifest& manifest, double area_jump);

}  // namespace celkit::pipeline
