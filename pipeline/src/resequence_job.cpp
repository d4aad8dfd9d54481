#include <celkit/pipeline/resequence_job.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/stopwatch.h>
#include <celkit/pipeline/preview.h>
#include <celkit/pipeline/sequence_map.h>
#include <celkit/resequence/sequence_path.h>
#include <celkit/pipeline/earlier_outputs.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

constexpr int kPreviewHeight = 360;
constexpr int kSheetTiles = 24;

// One frame of the clip: a library frame, or an inbetween of two at t.
struct ClipFrame {
  cv::Mat rgba;
  int frame = -1;      // library frame, or -1 for an inbetween
  int a = -1, b = -1;  // an inbetween's keys
  double t = 0;
  double jump = 0;     // px from the previous clip frame, on the output
};

// A step of the walk, from library frame a to b, and the inbetweens it gets: those a jump above
// the threshold needs, and those that stretch the clip to the length asked for.
struct Gap {
  int a = 0, b = 0;
  double exact = 0;          // px between the two library frames
  bool above = false;        // exact > the threshold: a jump
  int count = 0;             // inbetweens planned
  std::vector<ClipFrame> inbetweens;
  std::string problem;       // why a jump is not (fully) filled
};

std::vector<int> resolve_stops(const CharacterLibrary& library, const ResequenceOptions& o) {
  std::vector<std::string> names{o.from};
  names.insert(names.end(), o.via.begin(), o.via.end());
  names.push_back(o.to);
  std::vector<int> stops;
  for (const std::string& name : names) {
    const int i = library.find(name);
    if (i < 0) throw InputError((library.folder() / "manifest.json").string() + ": no frame " + name + " in the library");
    if (const std::string why = library.unusable(i); !why.empty())
      throw InputError("resequence: frame " + name + " cannot be a stop of the walk: it is " + why);
    stops.push_back(i);
  }
  return stops;
}

// "frame_0000..frame_0030 (31 frames)" for each component the stops touch.
std::string component_list(const CharacterLibrary& library, const resequence::Embedding& e, const std::vector<int>& stops) {
  std::string list;
  for (int c : {e.component[stops.front()], e.component[stops.back()]}) {
    std::vector<int> members;
    for (std::size_t i = 0; i < e.component.size(); ++i)
      if (e.component[i] == c) members.push_back(static_cast<int>(i));
    if (!list.empty()) list += "; ";
    list += "component " + std::to_string(c + 1) + ": " + library.stem(members.front()) + ".." + library.stem(members.back()) +
            " (" + std::to_string(members.size()) + " frames)";
  }
  return list;
}

bool filled_well(const Gap& g, const ResequenceOptions& o) { return o.fill != FillMode::None && g.problem.empty(); }

std::string frame_file(std::size_t i) {
  char name[48];
  std::snprintf(name, sizeof name, "frames/frame_%04zu.png", i);
  return name;
}

double step_between(const cv::Mat& a, const cv::Mat& b) { return hausdorff_distance(mask_from_image(a), mask_from_image(b)); }

// The inbetweens of one jump: `count` evenly spaced, and with `refine` each step that still
// exceeds the threshold halved, up to kMaxSubdivisions times.
void fill_gap(const CharacterLibrary& library, const ResequenceOptions& o, double max_jump, bool refine, Gap& jump) {
  const int count = jump.count;
  try {
    const RasterInbetween inbetween = library_inbetween(library, jump.a, jump.b, o.inbetween);
    std::map<double, cv::Mat> made{{0.0, library.cutout(jump.a)}, {1.0, library.cutout(jump.b)}};
    for (int i = 1; i <= count; ++i) made[static_cast<double>(i) / (count + 1)] = inbetween.at(static_cast<double>(i) / (count + 1)).rgba;
    for (int round = 0;; ++round) {
      std::vector<double> too_large;  // the middles of the steps above the threshold
      double largest = 0;
      for (auto it = std::next(made.begin()); it != made.end(); ++it) {
        const double step = step_between(std::prev(it)->second, it->second);
        largest = std::max(largest, step);
        if (step > max_jump) too_large.push_back(0.5 * (std::prev(it)->first + it->first));
      }
      if (too_large.empty() || !refine) break;
      if (round == kMaxSubdivisions) {
        char line[160];
        std::snprintf(line, sizeof line, "steps up to %.1f px remain after %zu inbetweens", largest, made.size() - 2);
        jump.problem = line;
        break;
      }
      for (double t : too_large) made[t] = inbetween.at(t).rgba;
    }
    for (auto& [t, image] : made)
      if (t > 0 && t < 1) jump.inbetweens.push_back({image, -1, jump.a, jump.b, t, 0});
  } catch (const Error& e) {
    jump.problem = std::string("no inbetween: ") + e.what();
  }
}

// gaps[s]: between path steps s - 1 and s (gaps[0] is empty).
std::vector<ClipFrame> assemble(const CharacterLibrary& library, const std::vector<resequence::PathStep>& path,
                                std::vector<Gap>& gaps) {
  std::vector<ClipFrame> clip;
  for (std::size_t s = 0; s < path.size(); ++s) {
    for (ClipFrame& f : gaps[s].inbetweens) clip.push_back(std::move(f));
    clip.push_back({library.cutout(path[s].frame), path[s].frame});
  }
  return clip;
}

// The walk: the smoothest, or with a length asked for, the smoothest of that length when the
// smoothest is longer; a shorter one is stretched by inbetweens (plan_gaps).
std::vector<resequence::PathStep> walk(const LibraryIndex& index, const std::vector<int>& stops, const ResequenceOptions& o,
                                      double max_jump) {
  resequence::PathOptions options{max_jump, o.fill != FillMode::None, 0};
  std::vector<resequence::PathStep> path = resequence::find_path(index.graph, stops, options);
  std::size_t length = path.size();
  for (const auto& step : path) length += step.inbetweens;
  if (o.frames <= 0 || path.empty() || (o.fill != FillMode::None && length <= static_cast<std::size_t>(o.frames)))
    return path;
  options.frames = o.frames;
  if (static_cast<double>(stops.size()) * index.graph.size() * o.frames > resequence::kMaxWalkStates)
    throw InputError("resequence: a walk of exactly " + std::to_string(o.frames) + " frames through " +
                     std::to_string(index.graph.size()) + " frames is too large to plan; ask for fewer frames (the "
                     "smoothest walk has " + std::to_string(length) + ")");
  return resequence::find_path(index.graph, stops, options);
}

// Each step's exact distance and inbetweens: a jump's by the fill mode, then, to reach
// o.frames, one more at a time to the step whose steps are largest.
std::vector<Gap> plan_gaps(const CharacterLibrary& library, const std::vector<resequence::PathStep>& path,
                           const ResequenceOptions& o, double max_jump) {
  std::vector<Gap> gaps(path.size());
  std::size_t length = path.size();
  for (std::size_t s = 1; s < path.size(); ++s) {
    Gap& g = gaps[s];
    g.a = path[s - 1].frame, g.b = path[s].frame;
    if (g.a != g.b) g.exact = hausdorff_distance(library.mask(g.a), library.mask(g.b));
    g.above = g.exact > max_jump;
    if (g.above && o.fill != FillMode::None)
      g.count = o.fill == FillMode::Count ? o.fill_count : resequence::inbetweens_needed(g.exact, max_jump);
    length += g.count;
  }
  if (o.fill == FillMode::None) return gaps;
  for (; o.frames > 0 && length < static_cast<std::size_t>(o.frames); ++length) {
    Gap* widest = nullptr;
    for (Gap& g : gaps)
      if (g.exact > 0 && (!widest || g.exact / (g.count + 1) > widest->exact / (widest->count + 1))) widest = &g;
    if (!widest) break;
    ++widest->count;
  }
  return gaps;
}

json sequence_json(const CharacterLibrary& library, const std::vector<ClipFrame>& clip, const std::vector<Gap>& gaps,
                   const ResequenceOptions& o, double max_jump) {
  json frames = json::array(), filled = json::array();
  for (std::size_t i = 0; i < clip.size(); ++i) {
    json f = {{"file", frame_file(i)}, {"jump_px", std::round(clip[i].jump * 100) / 100}};
    if (clip[i].frame >= 0)
      f["stem"] = library.stem(clip[i].frame);
    else
      f["inbetween"] = {{"a", library.stem(clip[i].a)}, {"b", library.stem(clip[i].b)}, {"t", clip[i].t}};
    frames.push_back(f);
  }
  for (const Gap& g : gaps) {
    if (!g.above && g.count == 0) continue;
    json r = {{"a", library.stem(g.a)}, {"b", library.stem(g.b)}, {"jump_px", std::round(g.exact * 100) / 100},
              {"above_threshold", g.above}, {"inbetweens", g.inbetweens.size()}, {"filled", filled_well(g, o)}};
    if (!g.problem.empty()) r["problem"] = g.problem;
    filled.push_back(r);
  }
  return {{"library", fs::absolute(o.library).string()}, {"from", o.from}, {"to", o.to}, {"via", o.via},
          {"max_jump_px", max_jump}, {"frames", frames}, {"filled_steps", filled}};
}

cv::Mat backdrop(const ResequenceOptions& o, cv::Size size) {
  if (o.background.empty()) return cv::Mat(size, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat shown = to_display(read_image(o.background)), fitted;
  cv::resize(shown, fitted, size, 0, 0, cv::INTER_AREA);
  return fitted;
}

void write_outputs(const CharacterLibrary& library, const resequence::Embedding& embedding, const std::vector<int>& stops,
                   const std::vector<ClipFrame>& clip, const std::vector<Gap>& gaps, const ResequenceOptions& o,
                   double max_jump) {
  const cv::Mat back = backdrop(o, library.frame_size());  // read before anything is written
  const OutputLock lock(o.output);
  const EarlierOutputs earlier(o.output);
  json outputs = json::array();
  std::vector<cv::Mat> preview(clip.size());
  tbb::parallel_for(std::size_t{0}, clip.size(), [&](std::size_t i) {
    write_image(o.output / frame_file(i), clip[i].rgba);
    const double scale = std::min(1.0, static_cast<double>(kPreviewHeight) / clip[i].rgba.rows);
    cv::resize(over_backdrop(clip[i].rgba, back), preview[i], cv::Size(), scale, scale, cv::INTER_AREA);
  });
  for (std::size_t i = 0; i < clip.size(); ++i) outputs.push_back({{"path", frame_file(i)}, {"kind", "frame"}});
  const json sequence = sequence_json(library, clip, gaps, o, max_jump);
  write_json(o.output / "sequence.json", sequence);
  std::vector<MapJump> marks;
  for (const Gap& g : gaps)
    if (g.above) marks.push_back({g.a, g.b, static_cast<int>(g.inbetweens.size()), filled_well(g, o)});
  std::vector<int> walk;
  for (const ClipFrame& f : clip)
    if (f.frame >= 0) walk.push_back(f.frame);
  write_image(o.output / "map.png", sequence_map(library, embedding, walk, stops, marks));
  std::vector<SheetTile> tiles;
  const std::size_t shown = std::min<std::size_t>(clip.size(), kSheetTiles);
  for (std::size_t k = 0; k < shown; ++k) {
    const std::size_t i = shown == clip.size() ? k : k * (clip.size() - 1) / (shown - 1);
    char caption[96];  // the stem of a library frame; an inbetween (framed red) its t
    if (clip[i].frame >= 0)
      std::snprintf(caption, sizeof caption, "%s", library.stem(clip[i].frame).c_str());
    else
      std::snprintf(caption, sizeof caption, "t = %.2f", clip[i].t);
    tiles.push_back({{preview[i]}, caption, clip[i].frame < 0});
  }
  write_image(o.output / "contact_sheet.png", contact_sheet(tiles, 6, 240));
  write_animation(o.output / "preview.gif", preview, o.fps);
  for (const char* f : {"sequence.json", "map.png", "contact_sheet.png", "preview.gif"})
    outputs.push_back({{"path", f}, {"kind", std::string(f) == "sequence.json" ? "sequence" : "preview"}});
  write_json(o.output / "manifest.json", {{"command", "resequence"}, {"library", fs::absolute(o.library).string()},
                                          {"from", o.from}, {"to", o.to}, {"via", o.via}, {"max_jump_px", max_jump},
                                          {"frames", clip.size()}, {"outputs", outputs}});
  earlier.remove_unlisted(outputs);
}

}  // namespace

ResequenceSummary run_resequence_job(const ResequenceOptions& o) {
  ResequenceSummary summary;
  const CharacterLibrary library(o.library);
  const std::vector<int> stops = resolve_stops(library, o);
  if (o.max_jump < 0) throw InputError("resequence: --max-jump must be positive");
  if (!o.background.empty() && !fs::is_regular_file(o.background))
    throw InputError(o.background.string() + ": no such background image");
  auto start = SteadyClock::now();
  const LibraryIndex index = library_index(library, o.index);
  summary.index_seconds = seconds_since(start);
  summary.max_jump = o.max_jump > 0 ? o.max_jump : index.default_max_jump;
  const std::vector<resequence::PathStep> path = walk(index, stops, o, summary.max_jump);
  if (path.empty() && o.frames > 0)
    throw InputError("resequence: no walk of " + std::to_string(o.frames) + " frames joins the stops; try more frames");
  if (path.empty())
    throw InputError("resequence: no walk joins " + o.from + " and " + o.to + " in the neighbour graph (" +
                     component_list(library, index.embedding, stops) + "); pass a waypoint or rebuild the index with more neighbours");

  start = SteadyClock::now();
  std::vector<Gap> gaps = plan_gaps(library, path, o, summary.max_jump);
  const std::size_t to_fill = std::count_if(gaps.begin(), gaps.end(), [](const Gap& g) { return g.count > 0; });
  std::atomic<std::size_t> filled{0};
  tbb::parallel_for(std::size_t{0}, gaps.size(), [&](std::size_t s) {
    if (gaps[s].count == 0) return;
    fill_gap(library, o, summary.max_jump, o.fill == FillMode::Auto, gaps[s]);
    o.progress(++filled, to_fill);
  });
  std::vector<ClipFrame> clip = assemble(library, path, gaps);
  for (std::size_t i = 1; i < clip.size(); ++i) {
    clip[i].jump = step_between(clip[i - 1].rgba, clip[i].rgba);
    summary.largest_step = std::max(summary.largest_step, clip[i].jump);
  }
  summary.fill_seconds = seconds_since(start);
  for (const Gap& g : gaps) {
    summary.inbetweens += g.inbetweens.size();
    if (!g.above) continue;
    ++summary.jumps;
    ++(filled_well(g, o) ? summary.filled : summary.unfilled);
    if (!g.problem.empty()) summary.problems.push_back(library.stem(g.a) + " -> " + library.stem(g.b) + ": " + g.problem);
  }
  summary.frames = clip.size();
  summary.library_frames = clip.size() - summary.inbetweens;
  start = SteadyClock::now();
  write_outputs(library, index.embedding, stops, clip, gaps, o, summary.max_jump);
  summary.write_seconds = seconds_since(start);
  return summary;
}

}  // namespace celkit::pipeline
