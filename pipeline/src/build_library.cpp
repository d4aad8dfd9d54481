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
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>
#include <celkit/core/fnv1a.h>
#include <celkit/core/image_io.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/stopwatch.h>
#include <celkit/pipeline/frame_reader.h>
#include <celkit/pipeline/library_manifest.h>
#include <celkit/pipeline/library_sequence.h>
#include <celkit/pipeline/library_shards.h>
#include <celkit/segment/features.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

using Clock = SteadyClock;

std::string fnv1a_of_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return to_hex(fnv1a(bytes.str()));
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

// A frame on its way through the build: decoded (with its neighbours, if the model wants
// flow), then segmented and written, then recorded.
struct FrameJob {
  std::size_t index = 0;
  DecodedFrame decoded;
  FrameRecord record;
};

class LibraryBuild {
 public:
  LibraryBuild(const LibraryBuildOptions& options, const segment::Segmenter& segmenter, std::string settings)
      : o_(options), segmenter_(segmenter), records_(options.frames.size()), done_(options.frames.size(), false) {
    std::tie(begin_, end_) = o_.shard ? shard_frames(*o_.shard, o_.frames.size()) : std::pair{std::size_t{0}, o_.frames.size()};
    manifest_.settings = std::move(settings);
  }

  // Reuses records of an earlier run for frames whose input and outputs are unchanged.
  void resume(const std::vector<FrameRecord>& earlier) {
    std::map<std::string, const FrameRecord*> by_input;
    for (const FrameRecord& r : earlier) by_input[r.input] = &r;
    for (std::size_t i = begin_; i < end_; ++i) {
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
    for (std::size_t i = begin_; i < end_; ++i)
      if (!done_[i]) todo.push_back(i);
    finished_ = skipped_;
    o_.progress(finished_, end_ - begin_);
    stream(todo);
    LibraryBuildSummary summary;
    summary.frames = end_ - begin_;
    summary.skipped = skipped_;
    summary.built = built_;
    std::lock_guard lock(mutex_);
    if (o_.shard) {
      save_records(!o_.progress.stop_requested() && finished_ == end_ - begin_);
    } else {
      collect_done();
      finish_library(o_.output, manifest_, o_.area_jump);
    }
    for (const FrameRecord& r : manifest_.frames) {  // what was written, sequence flags included
      summary.failed += r.failed();
      summary.flagged += !r.failed() && !r.flags.empty();
    }
    summary.seconds = seconds_since(start);
    return summary;
  }

 private:
  // Decode in order, then segment and write frames in parallel, then record them: at most two
  // frames per job in flight, so memory stays bounded however long the sequence.
  void stream(const std::vector<std::size_t>& todo) {
    using Job = std::shared_ptr<FrameJob>;
    FrameReader reader(o_.frames, segmenter_.needs_flow());
    std::size_t next = 0;
    const auto decode = [&](tbb::flow_control& fc) -> Job {
      if (next == todo.size() || o_.progress.stop_requested()) {
        fc.stop();
        return nullptr;
      }
      const std::size_t i = todo[next++];
      return std::make_shared<FrameJob>(FrameJob{i, reader.read(i), {}});
    };
    const auto segment_and_write = [&](Job job) {
      build_frame(*job);
      return job;
    };
    const auto keep_record = [&](Job job) { record(*job); };
    tbb::task_arena arena(o_.jobs > 0 ? o_.jobs : tbb::task_arena::automatic);
    arena.execute([&] {
      tbb::parallel_pipeline(2 * static_cast<std::size_t>(arena.max_concurrency()),
                             tbb::make_filter<void, Job>(tbb::filter_mode::serial_in_order, decode) &
                                 tbb::make_filter<Job, Job>(tbb::filter_mode::parallel, segment_and_write) &
                                 tbb::make_filter<Job, void>(tbb::filter_mode::serial_out_of_order, keep_record));
    });
  }

  void build_frame(FrameJob& job) {
    const fs::path& input = o_.frames[job.index];
    FrameRecord& r = job.record;
    r.input = input.string();
    const InputStamp stamp = stamp_of(input);
    r.input_bytes = stamp.bytes;
    r.input_mtime = stamp.mtime;
    cv::Mat frame, mask;
    segment::SegmentReport report;
    try {
      DecodedFrame& d = job.decoded;
      if (!d.frame) throw InputError(d.error);
      frame = *d.frame;  // shares the pixels
      cv::Mat flow;
      if (segmenter_.needs_flow()) {
        if (!d.previous && !d.next) throw InputError("rgb+flow needs an adjacent frame of the same size");
        flow = segment::flow_magnitude(d.previous.get(), frame, d.next.get());
      }
      d = {};  // the neighbours go as soon as the flow is made
      mask = segmenter_.segment(frame, flow, o_.morphology, &report);
    } catch (const Error& e) {
      FrameRecord failed;
      failed.input = r.input, failed.input_bytes = r.input_bytes, failed.input_mtime = r.input_mtime;
      r = std::move(failed);
      r.error = e.what();
      if (!r.error.starts_with(r.input)) r.error = r.input + ": " + r.error;
      r.flags = {kFlagFailed};
      return;
    }
    // A fault in writing is the output folder's (a full disk, a read-only folder), not the
    // frame's: it stops the build. The larger cutout goes first, so a full disk stops it
    // before a mask without its cutout is written.
    const std::string stem = input.stem().string();
    r.mask = "masks/" + stem + ".png";
    r.cutout = "cutouts/" + stem + (frame.depth() == CV_32F ? ".exr" : ".png");
    write_image(o_.output / r.cutout, cutout_of(frame, mask));
    write_image(o_.output / r.mask, mask);
    describe(r, frame, mask, report);
  }

  void record(FrameJob& job) {
    std::lock_guard lock(mutex_);
    records_[job.index] = std::move(job.record);
    done_[job.index] = true;
    ++built_;
    // A save rewrites every record so far, so on a long build it is spaced to cost at most a
    // twentieth of the time (kept at the interval on short ones).
    const Clock::duration spacing = std::max<Clock::duration>(o_.manifest_interval, 20 * last_save_cost_);
    if (o_.manifest_interval.count() == 0 || Clock::now() - last_save_ >= spacing)
      save_records(false);
    o_.progress(++finished_, end_ - begin_);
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

  // The records done so far, in sequence order, into manifest_.
  void collect_done() {
    manifest_.frames.clear();
    for (std::size_t i = begin_; i < end_; ++i)
      if (done_[i]) manifest_.frames.push_back(records_[i]);
  }

  // Caller holds mutex_. A shard writes its own record (library_shards.h), an unsharded build
  // the manifest; the whole-sequence flags and the contact sheet come at the end.
  void save_records(bool complete) {
    const auto start = Clock::now();
    collect_done();
    if (o_.shard) {
      ShardRecord shard;
      shard.shard = *o_.shard;
      shard.total_frames = o_.frames.size();
      shard.frame_list = frame_list_fingerprint(o_.frames);
      shard.area_jump = o_.area_jump;
      shard.complete = complete;
      shard.manifest = manifest_;
      write_shard_record(o_.output, shard);
    } else {
      write_manifest(o_.output, manifest_);
    }
    last_save_ = Clock::now();
    last_save_cost_ = last_save_ - start;
  }

  const LibraryBuildOptions& o_;
  const segment::Segmenter& segmenter_;
  std::vector<FrameRecord> records_;
  std::vector<bool> done_;
  std::size_t begin_ = 0, end_ = 0;  // the frames this build (or shard) builds
  LibraryManifest manifest_;
  std::mutex mutex_;
  std::size_t finished_ = 0, built_ = 0, skipped_ = 0;
  Clock::time_point last_save_ = Clock::now();
  Clock::duration last_save_cost_{};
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
  if (options.shard && (options.shard->count == 0 || options.shard->index >= options.shard->count))
    throw InputError("shard " + to_string(*options.shard) + ": the index must be below the number of shards");
  std::set<std::string> stems;
  for (const fs::path& f : options.frames)
    if (!stems.insert(f.stem().string()).second)
      throw InputError(f.string() + ": another frame has the same name stem; outputs would collide");
  const std::unique_ptr<segment::Segmenter> segmenter = model_segmenter(options);
  const std::string settings = settings_text(options, *segmenter);

  // A shard shares OUTDIR with the other shards and has its own folder alone; an unsharded build
  // has OUTDIR alone (which removes stale temporaries, masks/ and cutouts/ too).
  const OutputLock lock(options.output, options.shard ? OutputLock::Mode::Shared : OutputLock::Mode::Exclusive);
  const std::optional<OutputLock> shard_lock =
      options.shard ? std::optional<OutputLock>(std::in_place, shard_folder(options.output, *options.shard)) : std::nullopt;

  LibraryBuild build(options, *segmenter, settings);
  if (!options.force) {
    const fs::path earlier_path =
        options.shard ? shard_folder(options.output, *options.shard) / "shard.json" : options.output / "manifest.json";
    std::optional<LibraryManifest> earlier;
    if (options.shard) {
      if (std::optional<ShardRecord> shard = read_shard_record(shard_folder(options.output, *options.shard))) {
        if (shard->frame_list != frame_list_fingerprint(options.frames))
          throw InputError(earlier_path.string() + ": this shard was built from another frame list; pass --force to rebuild it");
        earlier = std::move(shard->manifest);
      }
    } else {
      earlier = read_manifest(options.output);
    }
    if (earlier) {
      if (nlohmann::json::parse(earlier->settings) != nlohmann::json::parse(settings))
        throw InputError(earlier_path.string() +
                         ": this library was built with another model or options; pass --force to rebuild it");
      build.resume(earlier->frames);
    }
  }
  return build.run();
}

}  // namespace celkit::pipeline
