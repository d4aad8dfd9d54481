#include <celkit/pipeline/library_sequence.h>

#include <algorithm>
#include <map>
#include <string>

#include <celkit/core/image_io.h>
#include <celkit/pipeline/preview.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

// Up to 12 frames spread over the sequence: frame, mask overlay, cutout. Returns its path
// relative to OUTDIR, or nothing if no frame is usable.
std::optional<std::string> write_contact_sheet(const fs::path& outdir, const std::vector<FrameRecord>& frames) {
  std::vector<std::size_t> usable;
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (!frames[i].failed()) usable.push_back(i);
  if (usable.empty()) return std::nullopt;
  const std::size_t shown = std::min<std::size_t>(12, usable.size());
  std::vector<SheetTile> tiles;
  for (std::size_t k = 0; k < shown; ++k) {
    const FrameRecord& r = frames[usable[shown == 1 ? 0 : k * (usable.size() - 1) / (shown - 1)]];
    const cv::Mat frame = read_image(r.input);
    const cv::Mat mask = read_image(outdir / r.mask);
    std::string caption = fs::path(r.input).filename().string();
    for (const std::string& f : r.flags) caption += " [" + f + "]";
    tiles.push_back({{to_display(frame), mask_overlay(frame, mask), over_checkerboard(read_image(outdir / r.cutout))},
                     caption, !r.flags.empty()});
  }
  write_image(outdir / "contact_sheet.png", contact_sheet(tiles, 3, 220));
  return "contact_sheet.png";
}

}  // namespace

void flag_sequence(std::vector<FrameRecord>& frames, double area_jump) {
  std::map<std::pair<int, int>, int> sizes;
  for (const FrameRecord& r : frames)
    if (!r.failed()) ++sizes[{r.width, r.height}];
  if (sizes.empty()) return;
  const auto common = std::max_element(sizes.begin(), sizes.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; })->first;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    FrameRecord& r = frames[i];
    std::erase_if(r.flags, [](const std::string& f) { return f == kFlagAreaJump || f == kFlagSizeDiffers; });
    if (r.failed()) continue;
    if (std::pair{r.width, r.height} != common) r.flags.push_back(kFlagSizeDiffers);
    std::vector<long> neighbours;
    for (std::size_t j = i >= 2 ? i - 2 : 0; j <= std::min(frames.size() - 1, i + 2); ++j)
      if (j != i && !frames[j].failed()) neighbours.push_back(frames[j].area);
    if (neighbours.empty()) continue;
    std::nth_element(neighbours.begin(), neighbours.begin() + neighbours.size() / 2, neighbours.end());
    const double median = static_cast<double>(neighbours[neighbours.size() / 2]);
    if (median > 0 && std::abs(r.area - median) > area_jump * median) r.flags.push_back(kFlagAreaJump);
  }
}

void finish_library(const fs::path& outdir, LibraryManifest& manifest, double area_jump) {
  flag_sequence(manifest.frames, area_jump);
  const std::optional<std::string> sheet = write_contact_sheet(outdir, manifest.frames);
  write_manifest(outdir, manifest, sheet ? std::vector<std::string>{*sheet} : std::vector<std::string>{});
}

}  // namespace celkit::pipeline
