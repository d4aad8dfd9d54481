#include <celkit/pipeline/build_library.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/stopwatch.h>
#include <celkit/pipeline/library_manifest.h>
#include <celkit/pipeline/preview.h>
#include <celkit/segment/features.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

using Clock = SteadyClock;

std::string fnv1a_of_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t hash = 1469598103934665603ull;
  for (char c; in.get(c);) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  std::ostringstream hex;
  hex << std::hex << hash;
  return hex.str();
}

// Everything that changes the outputs; a rerun with other settings must not mix results.
std::string settings_text(const LibraryBuildOptions& o, const segment::Segmenter& segmenter) {
  const segment::SegmentationModel& model = segmenter.model();
  nlohmann::json doc = {
      {"model", fs::absolute(o.model).lexically_normal().string()},
      {"model_fnv1a", fnv1a_of_file(o.model)},
      {"features", segment::to_string(model.features)},
      {"classification", o.classification == segment::Classification::Libsvm ? "libsvm" : "tabulated"},
      {"method", segment::to_string(segmenter.method())},
      {"largest_only", o.morphology.largest_only},
      {"min_area", o.morphology.min_area},
      {"keep_holes_above", o.morphology.keep_holes_above},
  };
  if (segmenter.method() == segment::Method::LineArt)
    doc["line_art"] = {{"paper_cut_cost", o.line_art.paper_cut_cost}, {"outline_margin", o.line_art.outline_margin}};
  return doc.dump();
}

struct InputStamp {
  std::uintmax_t bytes = 0;
  std::int64_t mtime = 0;
};

InputStamp stamp_of(const fs::path& path) {
  std::error_code ec;
  InputStamp s;
  s.bytes = fs::file_size(path, ec);
  const auto t = fs::last_write_time(path, ec);
  s.mtime = std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
  return s;
}

cv::Mat cutout_of(const cv::Mat& frame, const cv::Mat& mask) {
  const cv::Mat rgb = segment::to_rgb(frame);
  cv::Mat alpha;
  mask.convertTo(alpha, rgb.depth(), full_scale(rgb.depth()) / 255.0);
  cv::Mat rgba;
  cv::Mat planes[] = {rgb, alpha};
  cv::merge(planes, 2, rgba);
  rgba.setTo(cv::Scalar::all(0), mask == 0);  // straight alpha: colour under alpha 0 is unused
  return rgba;
}

class LibraryBuild {
 public:
  LibraryBuild(const LibraryBuildOptions& options, const segment::Segmenter& segmenter, std::string settings)
      : o_(options), segmenter_(segmenter), records_(options.frames.size()), done_(options.frames.size(), false) {
    manifest_.settings = std::move(settings);
  }

  // Reuses records of an earlier run for frames whose input and outputs are unchanged.
  void resume(const LibraryManifest& earlier) {
    std::map<std::string, const FrameRecord*> by_input;
    for (const FrameRecord& r : earlier.frames) by_input[r.input] = &r;
    for (std::size_t i = 0; i < o_.frames.size(); ++i) {
      const auto it = by_input.find(o_.frames[i].string());
      if (it == by_input.end() || it->second->failed()) continue;
      const FrameRecord& r = *it->second;
      const InputStamp s = stamp_of(o_.frames[i]);
      if (r.input_bytes == s.bytes && r.input_mtime == s.mtime && fs::exists(o_.output / r.mask) &&
          fs::exists(o_.output / r.cutout)) {
        records_[i] = r;
        done_[i] = true;
        ++skipped_;
      }
    }
  }

  LibraryBuildSummary run() {
    const auto start = Clock::now();
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < records_.size(); ++i)
      if (!done_[i]) todo.push_back(i);
    finished_ = skipped_;
    o_.progress(finished_, records_.size());
    // Frames in parallel, at most `jobs` at once; the classifier and morphology inside a frame
    // run in the same arena.
    tbb::task_arena arena(o_.jobs > 0 ? o_.jobs : tbb::task_arena::automatic);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, todo.size(), 1), [&](const auto& range) {
        for (std::size_t k = range.begin(); k != range.end(); ++k)
          if (!o_.progress.stop_requested()) build_frame(todo[k]);
      }, tbb::simple_partitioner());
    });
    finish_sequence_flags();
    LibraryBuildSummary summary;
    summary.frames = records_.size();
    summary.skipped = skipped_;
    for (const FrameRecord& r : records_) {
      summary.failed += r.failed();
      summary.flagged += !r.failed() && !r.flags.empty();
    }
    summary.built = built_;
    const std::string sheet = write_contact_sheet();
    std::lock_guard lock(mutex_);
    save_manifest(sheet.empty() ? std::vector<std::string>{} : std::vector<std::string>{sheet});
    summary.seconds = seconds_since(start);
    return summary;
  }

 private:
  std::optional<cv::Mat> read_neighbour(std::size_t i, cv::Size size) const {
    try {
      cv::Mat m = read_image(o_.frames[i]);
      if (m.size() == size) return m;
    } catch (const InputError&) {
    }
    return std::nullopt;
  }

  void build_frame(std::size_t i) {
    const fs::path& input = o_.frames[i];
    FrameRecord r;
    r.input = input.string();
    const InputStamp stamp = stamp_of(input);
    r.input_bytes = stamp.bytes;
    r.input_mtime = stamp.mtime;
    try {
      const cv::Mat frame = read_image(input);
      cv::Mat flow;
      if (segmenter_.needs_flow()) {
        std::optional<cv::Mat> previous, next;
        if (i > 0) previous = read_neighbour(i - 1, frame.size());
        if (i + 1 < o_.frames.size()) next = read_neighbour(i + 1, frame.size());
        if (!previous && !next) throw InputError("rgb+flow needs an adjacent frame of the same size");
        flow = segment::flow_magnitude(previous ? &*previous : nullptr, frame, next ? &*next : nullptr);
      }
      segment::SegmentReport report;
      const cv::Mat mask = segmenter_.segment(frame, flow, o_.morphology, &report);
      const std::string stem = input.stem().string();
      r.mask = "masks/" + stem + ".png";
      r.cutout = "cutouts/" + stem + (frame.depth() == CV_32F ? ".exr" : ".png");
      write_image(o_.output / r.mask, mask);
      write_image(o_.output / r.cutout, cutout_of(frame, mask));
      describe(r, frame, mask, report);
    } catch (const Error& e) {
      FrameRecord failed;
      failed.input = r.input, failed.input_bytes = r.input_bytes, failed.input_mtime = r.input_mtime;
      r = std::move(failed);
      r.error = e.what();
      if (!r.error.starts_with(r.input)) r.error = r.input + ": " + r.error;
      r.flags = {kFlagFailed};
    }
    std::lock_guard lock(mutex_);
    records_[i] = std::move(r);
    done_[i] = true;
    ++built_;
    if (Clock::now() - last_save_ >= o_.manifest_interval) save_manifest({});
    o_.progress(++finished_, records_.size());
  }

  void describe(FrameRecord& r, const cv::Mat& frame, const cv::Mat& mask,
                const segment::SegmentReport& segment_report) const {
    const segment::MorphologyReport& report = segment_report.morphology;
    r.width = frame.cols;
    r.height = frame.rows;
    r.area = cv::countNonZero(mask);
    const cv::Rect box = r.area ? cv::boundingRect(mask) : cv::Rect();
    r.bbox[0] = box.x, r.bbox[1] = box.y, r.bbox[2] = box.width, r.bbox[3] = box.height;
    const cv::Moments m = cv::moments(mask, true);
    if (m.m00 > 0) r.centroid[0] = m.m10 / m.m00, r.centroid[1] = m.m01 / m.m00;
    r.regions_found = report.regions;
    r.regions_dropped = report.regions_removed;
    r.dropped_area = report.removed_area;
    r.largest_dropped_area = report.largest_removed_area;
    r.holes_filled = report.holes_filled;
    r.filled_area = report.filled_area;
    r.holes_kept = report.holes_kept;
    r.closed_area = segment_report.line_art.closed_area;
    r.confidence = segment_report.confidence();
    r.method = segment::to_string(segmenter_.method());
    if (r.area == 0) r.flags.push_back(kFlagEmpty);
    if (r.area && (box.x == 0 || box.y == 0 || box.br().x == frame.cols || box.br().y == frame.rows))
      r.flags.push_back(kFlagTouchesBorder);
    // A dropped region at least a tenth of what was kept may have been part of the character.
    if (r.area && report.largest_removed_area * 10 >= r.area) r.flags.push_back(kFlagLargeRegionRemoved);
    if (r.area && r.confidence < o_.min_confidence) r.flags.push_back(kFlagLowConfidence);
  }

  // Flags that need the whole sequence: frame size against the most common one; area against
  // the median of up to two neighbours on each side.
  void finish_sequence_flags() {
    std::map<std::pair<int, int>, int> sizes;
    for (const FrameRecord& r : records_)
      if (!r.failed()) ++sizes[{r.width, r.height}];
    if (sizes.empty()) return;
    const auto common = std::max_element(sizes.begin(), sizes.end(),
                                         [](const auto& a, const auto& b) { return a.second < b.second; })->first;
    for (std::size_t i = 0; i < records_.size(); ++i) {
      FrameRecord& r = records_[i];
      std::erase_if(r.flags, [](const std::string& f) { return f == kFlagAreaJump || f == kFlagSizeDiffers; });
      if (r.failed()) continue;
      if (std::pair{r.width, r.height} != common) r.flags.push_back(kFlagSizeDiffers);
      std::vector<long> neighbours;
      for (std::size_t j = i >= 2 ? i - 2 : 0; j <= std::min(records_.size() - 1, i + 2); ++j)
        if (j != i && !records_[j].failed()) neighbours.push_back(records_[j].area);
      if (neighbours.empty()) continue;
      std::nth_element(neighbours.begin(), neighbours.begin() + neighbours.size() / 2, neighbours.end());
      const double median = static_cast<double>(neighbours[neighbours.size() / 2]);
      if (median > 0 && std::abs(r.area - median) > o_.area_jump * median) r.flags.push_back(kFlagAreaJump);
    }
  }

  // Up to 12 frames spread over the sequence: frame, mask overlay, cutout. Returns its path.
  std::string write_contact_sheet() const {
    std::vector<std::size_t> usable;
    for (std::size_t i = 0; i < records_.size(); ++i)
      if (!records_[i].failed()) usable.push_back(i);
    if (usable.empty()) return {};
    const std::size_t shown = std::min<std::size_t>(12, usable.size());
    std::vector<SheetTile> tiles;
    for (std::size_t k = 0; k < shown; ++k) {
      const FrameRecord& r = records_[usable[shown == 1 ? 0 : k * (usable.size() - 1) / (shown - 1)]];
      const cv::Mat frame = read_image(r.input);
      const cv::Mat mask = read_image(o_.output / r.mask);
      std::string caption = fs::path(r.input).filename().string();
      for (const std::string& f : r.flags) caption += " [" + f + "]";
      tiles.push_back({{to_display(frame), mask_overlay(frame, mask), over_checkerboard(read_image(o_.output / r.cutout))},
                       caption, !r.flags.empty()});
    }
    write_image(o_.output / "contact_sheet.png", contact_sheet(tiles, 3, 220));
    return "contact_sheet.png";
  }

  // Caller holds mutex_.
  void save_manifest(const std::vector<std::string>& extra) {
    manifest_.frames.clear();
    for (std::size_t i = 0; i < records_.size(); ++i)
      if (done_[i]) manifest_.frames.push_back(records_[i]);
    write_manifest(o_.output, manifest_, extra);
    last_save_ = Clock::now();
  }

  const LibraryBuildOptions& o_;
  const segment::Segmenter& segmenter_;
  std::vector<FrameRecord> records_;
  std::vector<bool> done_;
  LibraryManifest manifest_;
  std::mutex mutex_;
  std::size_t finished_ = 0, built_ = 0, skipped_ = 0;
  Clock::time_point last_save_ = Clock::now();
};

// The model's segmenter; a fault of the model is reported with its file name.
std::unique_ptr<segment::Segmenter> model_segmenter(const LibraryBuildOptions& o) {
  segment::SegmentationModel model = segment::load_model(o.model);
  try {
    return std::make_unique<segment::Segmenter>(std::move(model), o.classification, o.method, o.line_art);
  } catch (const InputError& e) {
    throw InputError(o.model.string() + ": " + e.what());
  }
}

}  // namespace

LibraryBuildSummary build_library(const LibraryBuildOptions& options) {
  if (options.frames.empty()) throw InputError("no frames to build a library from");
  std::set<std::string> stems;
  for (const fs::path& f : options.frames)
    if (!stems.insert(f.stem().string()).second)
      throw InputError(f.string() + ": another frame has the same name stem; outputs would collide");
  const std::unique_ptr<segment::Segmenter> segmenter = model_segmenter(options);
  const std::string settings = settings_text(options, *segmenter);

  const OutputLock lock(options.output);  // which removes stale temporaries, masks/ and cutouts/ too

  LibraryBuild build(options, *segmenter, settings);
  if (!options.force)
    if (const auto earlier = read_manifest(options.output)) {
      if (nlohmann::json::parse(earlier->settings) != nlohmann::json::parse(settings))
        throw InputError((options.output / "manifest.json").string() +
                         ": this library was built with another model or options; pass --force to rebuild it");
      build.resume(*earlier);
    }
  return build.run();
}

}  // namespace celkit::pipeline
