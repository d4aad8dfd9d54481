#include <celkit/pipeline/repair_job.h>

#include <algorithm>
#include <atomic>
#include <map>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/stopwatch.h>
#include <celkit/core/rgba.h>
#include <celkit/pipeline/preview.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

constexpr std::size_t kSheetFrames = 12;

std::vector<int> frames_to_repair(const CharacterLibrary& library, const RepairOptions& o) {
  std::vector<int> damaged;
  for (const std::string& stem : o.frames) {
    const int i = library.find(stem);
    if (i < 0) throw InputError((library.folder() / "manifest.json").string() + ": no frame " + stem + " in the library");
    damaged.push_back(i);
  }
  if (o.frames.empty())
    for (std::size_t i = 0; i < library.size(); ++i)
      if (is_damaged(library.frames()[i])) damaged.push_back(static_cast<int>(i));
  std::sort(damaged.begin(), damaged.end());
  damaged.erase(std::unique(damaged.begin(), damaged.end()), damaged.end());
  return damaged;
}

// The record of a remade frame: where its files are and what its mask measures.
FrameRecord repaired_record(FrameRecord r, const std::string& stem, const cv::Mat& rgba) {
  const cv::Mat mask = mask_from_image(rgba);
  r.mask = "masks/" + stem + ".png";
  r.cutout = "cutouts/" + stem + (rgba.depth() == CV_32F ? ".exr" : ".png");
  r.width = rgba.cols, r.height = rgba.rows;
  r.area = cv::countNonZero(mask);
  const cv::Rect box = cv::boundingRect(mask);
  r.bbox[0] = box.x, r.bbox[1] = box.y, r.bbox[2] = box.width, r.bbox[3] = box.height;
  const cv::Moments m = cv::moments(mask, true);
  if (m.m00 > 0) r.centroid[0] = m.m10 / m.m00, r.centroid[1] = m.m01 / m.m00;
  r.flags.clear();
  r.error.clear();
  r.confidence = 1;
  r.method = "repair";
  return r;
}

void copy_atomically(const fs::path& from, const fs::path& to) {
  write_atomically(to, [&](const fs::path& tmp) { fs::copy_file(from, tmp, fs::copy_options::overwrite_existing); });
}

// The frame moved by d pixels (premultiplied, so that the edge blends with transparency).
cv::Mat shifted(const cv::Mat& rgba, cv::Point2d d) {
  if (d == cv::Point2d(0, 0)) return rgba;
  const cv::Matx23d move(1, 0, d.x, 0, 1, d.y);
  cv::Mat out;
  cv::warpAffine(premultiply(straight_rgba(rgba)), out, move, rgba.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar::all(0));
  return unpremultiply(out, rgba.depth());
}

// The frames around a hole where their silhouettes stand, against the hole's first key.
std::vector<resequence::FramePosition> positions(const CharacterLibrary& library, const RepairSource& s) {
  std::vector<resequence::FramePosition> out(s.around.size());
  const cv::Mat reference = library.mask(s.a);
  tbb::parallel_for(std::size_t{0}, s.around.size(), [&](std::size_t k) {
    const int i = s.around[k];
    out[k] = {i, resequence::silhouette_offset(reference, i == s.a ? reference : library.mask(i))};
  });
  return out;
}

cv::Mat sheet(const CharacterLibrary& library, const std::vector<RepairedFrame>& repaired) {
  std::vector<SheetTile> tiles;
  for (std::size_t k = 0; k < std::min(kSheetFrames, repaired.size()); ++k) {
    const int i = repaired[k].source.frame;
    const bool had = library.unusable(i).empty();
    const cv::Mat before = had ? over_checkerboard(library.cutout(i)) : cv::Mat(repaired[k].rgba.size(), CV_8UC3, cv::Scalar(90, 40, 40));
    tiles.push_back({{before, over_checkerboard(repaired[k].rgba)}, library.stem(i) + " before, after", false});
  }
  return contact_sheet(tiles, 4, 320);
}

}  // namespace

bool is_damaged(const FrameRecord& r) {
  for (const std::string& f : r.flags)
    if (f == kFlagFailed || f == kFlagEmpty || f == kFlagAreaJump || f == kFlagLowConfidence) return true;
  return r.failed() || r.area == 0;
}

std::vector<RepairSource> repair_sources(const CharacterLibrary& library, const std::vector<int>& damaged,
                                         int weave_window) {
  std::vector<bool> bad(library.size(), false);
  for (int i : damaged) bad[i] = true;
  const auto good = [&](int i) { return !bad[i] && library.unusable(i).empty(); };
  std::vector<RepairSource> sources;
  for (int k : damaged) {
    RepairSource s;
    s.frame = k;
    for (int i = k - 1; i >= 0 && s.a < 0; --i)
      if (good(i)) s.a = i;
    for (int i = k + 1; i < static_cast<int>(library.size()) && s.b < 0; ++i)
      if (good(i)) s.b = i;
    if (s.a < 0 && s.b < 0) throw InputError("repair: " + library.stem(k) + " has no good frame to be remade from");
    if (s.a < 0) std::swap(s.a, s.b);  // held: the one good side
    if (s.b >= 0) s.t = static_cast<double>(k - s.a) / (s.b - s.a);
    const int n = static_cast<int>(library.size());
    for (int side : {-1, 1}) {
      if (s.b < 0) break;  // held: nothing to move
      for (int i = k + side, taken = 0; taken < weave_window && i >= 0 && i < n; i += side)
        if (good(i)) s.around.push_back(i), ++taken;
    }
    sources.push_back(s);
  }
  return sources;
}

std::vector<RepairedFrame> repair_frames(const CharacterLibrary& library, const std::vector<RepairSource>& sources,
                                         const RasterInbetweenOptions& options, const Progress& progress) {
  std::map<std::pair<int, int>, std::vector<std::size_t>> holes;  // key pair -> the frames it remakes
  for (std::size_t k = 0; k < sources.size(); ++k) holes[{sources[k].a, sources[k].b}].push_back(k);
  std::vector<std::pair<std::pair<int, int>, std::vector<std::size_t>>> list(holes.begin(), holes.end());
  std::vector<RepairedFrame> out(sources.size());
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(std::size_t{0}, list.size(), [&](std::size_t h) {
    const auto [keys, members] = list[h];
    if (keys.second < 0) {
      for (std::size_t k : members) out[k] = {sources[k], library.cutout(keys.first), {}};
    } else {
      const RasterInbetween inbetween = library_inbetween(library, keys.first, keys.second, options);
      const std::vector<resequence::FramePosition> around = positions(library, sources[members.front()]);
      for (std::size_t k : members) {
        const RepairSource& s = sources[k];
        const resequence::WeaveEstimate weave = resequence::weave_correction(around, s.a, s.b, s.frame);
        out[k] = {s, shifted(inbetween.at(s.t).rgba, weave.shift), weave};
      }
    }
    progress(done += members.size(), sources.size());
  });
  return out;
}

RepairSummary run_repair_job(const RepairOptions& o) {
  const auto start = SteadyClock::now();
  const CharacterLibrary library(o.library);
  std::error_code same;
  if (fs::equivalent(o.library, o.output, same))
    throw InputError(o.output.string() + ": the repaired library goes to another folder than the library");
  const std::vector<int> damaged = frames_to_repair(library, o);
  if (damaged.empty()) throw InputError(o.library.string() + ": no frame is flagged for repair; name them with --frames");
  const std::vector<RepairedFrame> repaired =
      repair_frames(library, repair_sources(library, damaged, o.weave_window), o.inbetween, o.progress);

  const OutputLock lock(o.output);
  LibraryManifest manifest{library.settings(), library.frames()};
  std::vector<bool> remade(library.size(), false);
  json report = json::array();
  RepairSummary summary;
  for (const RepairedFrame& r : repaired) {
    const int i = r.source.frame;
    remade[i] = true;
    FrameRecord& record = manifest.frames[i];
    record = repaired_record(record, library.stem(i), r.rgba);
    write_image(o.output / record.mask, mask_from_image(r.rgba));
    write_image(o.output / record.cutout, r.rgba);
    json entry = {{"stem", library.stem(i)}};
    if (r.source.b < 0) {
      entry["held"] = library.stem(r.source.a);
      ++summary.held;
    } else {
      entry["a"] = library.stem(r.source.a), entry["b"] = library.stem(r.source.b), entry["t"] = r.source.t;
      entry["weave_shift_px"] = {r.weave.shift.x, r.weave.shift.y};
      entry["weave_px"] = r.weave.weave_px;
      entry["weave_frames"] = r.weave.frames;
      ++summary.repaired;
    }
    report.push_back(entry);
  }
  tbb::parallel_for(std::size_t{0}, library.size(), [&](std::size_t i) {
    if (remade[i] || library.frames()[i].failed()) return;
    copy_atomically(o.library / library.frames()[i].mask, o.output / library.frames()[i].mask);
    copy_atomically(o.library / library.frames()[i].cutout, o.output / library.frames()[i].cutout);
  });
  write_image(o.output / "contact_sheet.png", sheet(library, repaired));
  write_json(o.output / "repair.json", {{"library", fs::absolute(o.library).string()}, {"frames", report}});
  write_manifest(o.output, manifest, {"contact_sheet.png", "repair.json"});
  summary.seconds = seconds_since(start);
  return summary;
}

}  // namespace celkit::pipeline
