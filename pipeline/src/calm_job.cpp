#include <celkit/pipeline/calm_job.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/stopwatch.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/calm/calm_edits.h>
#include <celkit/pipeline/tween_keys.h>
#include <celkit/vectorize/vectorizer.h>
#include <celkit/pipeline/earlier_outputs.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

constexpr int kPreviewFps = 12;
constexpr int kOnionFrames = 5;

bool is_frame_file(const fs::path& p) {
  return p.extension() == ".json" || p.extension() == ".svg" || has_image_extension(p);
}

std::vector<fs::path> expand_inputs(const std::vector<fs::path>& inputs) {
  std::vector<fs::path> out;
  for (const fs::path& input : inputs) {
    if (!fs::is_directory(input)) {
      out.push_back(input);
      continue;
    }
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(input))
      if (entry.is_regular_file() && is_frame_file(entry.path())) found.push_back(entry.path());
    if (found.empty()) throw InputError(input.string() + ": no frames (JSON, SVG or images) in this folder");
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

StrokeGraph read_frame(const fs::path& path) {
  if (!fs::is_regular_file(path)) throw InputError(path.string() + ": no such file");
  if (path.extension() == ".json") return read_stroke_graph(path);
  if (path.extension() == ".svg") return stroke_graph_from_svg(path);
  vectorize::VectorizeOptions options;
  options.consolidate.mode = vectorize::Consolidate::Off;
  return vectorize::vectorize_image(read_image(path), options);
}

std::string reduction_folder(double r) {
  char name[32];
  std::snprintf(name, sizeof name, "reduction_%03d", static_cast<int>(std::lround(100 * r)));
  return name;
}

// Frames over one another on white, the oldest lightest, the newest black.
cv::Mat onion_panel(const std::vector<StrokeGraph>& frames) {
  cv::Mat panel(frames[0].height, frames[0].width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const double grey = 200.0 * (frames.size() - 1 - k) / std::max<std::size_t>(1, frames.size() - 1);
    panel.setTo(cv::Scalar(grey, grey, grey + 30 * (k + 1 < frames.size())), render_strokes(frames[k], panel.size()));
  }
  return panel;
}

cv::Mat side_by_side(const std::vector<cv::Mat>& panels) {
  cv::Mat out;
  cv::hconcat(panels, out);
  return out;
}

// The onion sheet and the animated preview: the input's panel, then one per reduction.
void write_previews(const fs::path& output, const std::vector<StrokeGraph>& frames,
                    const std::vector<std::vector<StrokeGraph>>& out, const std::vector<std::vector<cv::Mat>>& drawn,
                    CalmJobSummary& summary) {
  const std::size_t first = frames.size() > kOnionFrames ? (frames.size() - kOnionFrames) / 2 : 0;
  const std::size_t count = std::min<std::size_t>(kOnionFrames, frames.size());
  std::vector<cv::Mat> onion{onion_panel({frames.begin() + first, frames.begin() + first + count})};
  for (const auto& sequence : out) onion.push_back(onion_panel({sequence.begin() + first, sequence.begin() + first + count}));
  summary.onion = output / "onion.png";
  write_image(summary.onion, side_by_side(onion));
  std::vector<cv::Mat> animation;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    std::vector<cv::Mat> panels{render_line_art(frames[i])};
    for (const auto& d : drawn) panels.push_back(d[i]);
    cv::Mat frame;
    cv::resize(side_by_side(panels), frame, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    cv::cvtColor(frame, frame, cv::COLOR_GRAY2RGB);  // GIF holds colour only
    animation.push_back(frame);
  }
  summary.preview = output / "preview.gif";
  write_animation(summary.preview, animation, kPreviewFps);
}

// The options with the keys and the pins' frames, which the user names by stem, as indices.
calm::CalmOptions frames_named(const CalmJobOptions& o, const std::vector<fs::path>& paths) {
  const auto index_of = [&](const std::string& stem, const std::string& what) {
    const auto it = std::find_if(paths.begin(), paths.end(), [&](const fs::path& p) { return p.stem() == stem; });
    if (it == paths.end()) throw InputError(what + stem + ", which is not in the sequence");
    return static_cast<int>(it - paths.begin());
  };
  calm::CalmOptions options = o.calm;
  for (const std::string& stem : o.keys) options.sampling.keys.push_back(index_of(stem, "calm: key frame "));
  if (o.edits.empty()) return options;
  const std::string pin = o.edits.string() + ": a pin names frame ";
  for (const calm::FramePin& p : calm::read_calm_edits(o.edits))
    options.pins[{index_of(p.from_frame, pin), index_of(p.to_frame, pin)}].push_back(p.pin);
  return options;
}

}  // namespace

std::vector<StrokeGraph> read_calm_frames(const std::vector<fs::path>& inputs, std::vector<fs::path>* paths,
                                          const Progress& progress) {
  const std::vector<fs::path> files = expand_inputs(inputs);
  std::vector<StrokeGraph> frames(files.size());
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(std::size_t{0}, files.size(), [&](std::size_t i) {
    frames[i] = read_frame(files[i]);
    progress(++done, files.size());
  });
  for (std::size_t i = 1; i < frames.size(); ++i) {
    if (frames[i].width != frames[0].width || frames[i].height != frames[0].height)
      throw InputError(files[i].string() + ": " + std::to_string(frames[i].width) + "x" + std::to_string(frames[i].height) +
                       ", but " + files[0].string() + " is " + std::to_string(frames[0].width) + "x" +
                       std::to_string(frames[0].height) + " (a sequence has one size)");
  }
  if (paths) *paths = files;
  return frames;
}

CalmJobSummary run_calm_job(const CalmJobOptions& o) {
  CalmJobSummary summary;
  for (double r : o.reductions)
    if (!(r >= 0 && r <= 1)) throw InputError("calm: a reduction of " + std::to_string(r) + " is outside [0, 1]");
  auto start = SteadyClock::now();
  std::vector<fs::path> paths;
  const std::vector<StrokeGraph> frames = read_calm_frames(o.frames, &paths, o.progress);
  summary.read_seconds = seconds_since(start);
  summary.frames = frames.size();
  if (frames.size() < 2) throw InputError("calm: a sequence needs two frames at least");
  const calm::CalmOptions options = frames_named(o, paths);
  start = SteadyClock::now();
  const calm::NoiseControl control(frames, options, o.progress);
  std::vector<std::vector<StrokeGraph>> out(o.reductions.size(), std::vector<StrokeGraph>(frames.size()));
  tbb::parallel_for(std::size_t{0}, frames.size(), [&](std::size_t i) {
    for (std::size_t r = 0; r < o.reductions.size(); ++r) out[r][i] = control.at(i, o.reductions[r]);
  });
  summary.calm_seconds = seconds_since(start);
  summary.representatives = control.representatives();

  start = SteadyClock::now();
  const OutputLock lock(o.output);
  const EarlierOutputs earlier(o.output);
  nlohmann::json outputs = nlohmann::json::array();
  std::vector<std::vector<cv::Mat>> drawn(o.reductions.size(), std::vector<cv::Mat>(frames.size()));
  for (std::size_t r = 0; r < o.reductions.size(); ++r) {
    const fs::path folder = o.output / reduction_folder(o.reductions[r]);
    tbb::parallel_for(std::size_t{0}, frames.size(), [&](std::size_t i) {
      const std::string stem = paths[i].stem().string();
      write_stroke_graph(folder / (stem + ".json"), out[r][i]);
      write_text_atomically(folder / (stem + ".svg"), stroke_graph_svg(out[r][i]));
      drawn[r][i] = render_line_art(out[r][i]);
      write_image(folder / (stem + ".png"), drawn[r][i]);
    });
    for (std::size_t i = 0; i < frames.size(); ++i)
      for (const char* ext : {"json", "svg", "png"})
        outputs.push_back({{"path", reduction_folder(o.reductions[r]) + "/" + paths[i].stem().string() + "." + ext},
                           {"kind", std::string("frame ") + ext}, {"frame", i}, {"reduction", o.reductions[r]}});
  }
  write_previews(o.output, frames, out, drawn, summary);
  outputs.push_back({{"path", "onion.png"}, {"kind", "preview"}});
  outputs.push_back({{"path", "preview.gif"}, {"kind", "preview"}});
  nlohmann::json inputs = nlohmann::json::array();
  for (const auto& p : paths) inputs.push_back(p.string());
  write_json(o.output / "manifest.json",
             {{"command", "calm"}, {"frames", inputs}, {"representative_frames", summary.representatives},
              {"window", options.sampling.keys.empty() ? nlohmann::json(options.sampling.window) : nlohmann::json()},
              {"centring_radius", options.centring_radius},
              {"timing", options.timing == calm::Timing::even ? "even" : "slow-in-out"},
              {"reductions", o.reductions}, {"outputs", outputs}});
  earlier.remove_unlisted(outputs);
  summary.write_seconds = seconds_since(start);
  return summary;
}

}  // namespace celkit::pipeline
