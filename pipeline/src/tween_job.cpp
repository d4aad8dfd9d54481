#include <celkit/pipeline/tween_job.h>

#include <algorithm>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/key_ink.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/stopwatch.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/core/timing.h>
#include <celkit/pipeline/evaluate_match.h>
#include <celkit/pipeline/output_names.h>
#include <celkit/pipeline/tween_keys.h>
#include <celkit/tween/segmented_tween.h>
#include <celkit/tween/tween_edits.h>
#include <celkit/kort/rules.h>
#include <celkit/pipeline/earlier_outputs.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

const cv::Scalar kBoneColours[] = {{160, 60, 200}, {255, 140, 0}, {0, 120, 160}, {220, 60, 60},
                                   {170, 170, 0}, {200, 0, 140}, {40, 120, 40}, {170, 90, 0}};

cv::Point subpixel(cv::Point2d p) { return {cvRound(p.x * 16), cvRound(p.y * 16)}; }

void draw_skeleton(cv::Mat& sheet, const tween::Skeleton& s, cv::Scalar colour, int width) {
  for (const auto& bone : s.bones) cv::line(sheet, subpixel(s.from(bone)), subpixel(s.to(bone)), colour, width, cv::LINE_AA, 4);
  for (const auto& joint : s.joints) cv::circle(sheet, subpixel(joint.position), 3 * 16, colour, width, cv::LINE_AA, 4);
}

// The skeletons of the keys (darker blue, red) and inbetweens (grey), and key A's matched
// vertices in the colour of their bones.
void draw_skeletal(cv::Mat& sheet, const tween::SkeletalInterpolation& sk, const std::vector<double>& ts) {
  const auto attachment = sk.attachment();
  for (std::size_t c = 0; c < attachment.size(); ++c) {
    const Polyline line = sk.stroke_at(c, 0);
    for (std::size_t i = 0; i < line.size(); ++i) {
      cv::circle(sheet, subpixel(line[i]), 16, kBoneColours[attachment[c][i] % std::size(kBoneColours)], cv::FILLED, cv::LINE_AA, 4);
    }
  }
  for (double t : ts) draw_skeleton(sheet, sk.skeleton_at(t), {150, 150, 150}, 1);
  draw_skeleton(sheet, sk.skeleton_a(), {30, 90, 200}, 2);
  draw_skeleton(sheet, sk.skeleton_b(), {200, 40, 40}, 2);
}

// {"a", "b", "b_fitted", "attachment": [{"stroke", "bones": [{"bone", "from", "to"}]}],
// "joint_paths": {"<joint id>": [[x, y], ...]}}: the vertex runs are of the matched stroke
// resampled for the tween (key A's side; `strokes`, per run of the interpolation, its key A
// stroke id); each joint's path sampled at 24 even times.
constexpr int kJointPathSamples = 24;
nlohmann::json skeletal_json(const tween::SkeletalInterpolation& sk, const std::vector<int>& strokes) {
  nlohmann::json runs = nlohmann::json::array();
  const auto attachment = sk.attachment();
  for (std::size_t c = 0; c < attachment.size(); ++c) {
    nlohmann::json bones = nlohmann::json::array();
    for (std::size_t i = 0; i < attachment[c].size(); ++i) {
      if (i == 0 || attachment[c][i] != attachment[c][i - 1]) bones.push_back({{"bone", sk.skeleton_a().bones[attachment[c][i]].id}, {"from", i}});
      bones.back()["to"] = i;
    }
    runs.push_back({{"stroke", strokes[c]}, {"bones", bones}});
  }
  nlohmann::json paths = nlohmann::json::object();
  for (int i = 0; i < kJointPathSamples; ++i) {
    const tween::Skeleton at = sk.skeleton_at(static_cast<double>(i) / (kJointPathSamples - 1));
    for (const auto& j : at.joints) paths[j.id].push_back({j.position.x, j.position.y});
  }
  return {{"a", tween::skeleton_json(sk.skeleton_a())}, {"b", tween::skeleton_json(sk.skeleton_b())},
          {"b_fitted", sk.fitted_b()}, {"attachment", runs}, {"joint_paths", paths}};
}

// What the outputs need from either matcher: the keys as matched, every path to draw, and with
// a skeleton the interpolation that carries it.
struct TweenRun {
  const StrokeGraph& a;
  const StrokeGraph& b;
  std::vector<Polyline> trajectories;
  const tween::SkeletalInterpolation* skeletal = nullptr;
  std::pair<cv::Mat, cv::Mat> scans;  // when both keys are scans: the inbetweens drawn with their ink
};

// The keys' scans when both keys are scans and the PNGs are to carry their ink, else none.
std::pair<cv::Mat, cv::Mat> scans_of(const TweenJobOptions& o) {
  if (o.draw_strokes || !is_scan_key(o.key_a) || !is_scan_key(o.key_b)) return {};
  return {read_image(o.key_a), read_image(o.key_b)};
}

// Keys and inbetweens drawn over one another on white, then every trajectory on top.
cv::Mat onion_sheet(const TweenRun& run, const std::vector<TracedInbetween>& frames, const std::vector<double>& ts) {
  cv::Mat sheet(run.a.height, run.a.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto paint = [&](const StrokeGraph& g, cv::Scalar colour) {
    sheet.setTo(colour, render_strokes(g, sheet.size()));
  };
  paint(run.a, {120, 160, 235});
  paint(run.b, {235, 130, 120});
  for (const auto& frame : frames) paint(frame.graph, {90, 90, 90});
  for (const auto& path : run.trajectories) {
    std::vector<cv::Point> points;
    for (const auto& p : path) points.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));
    cv::polylines(sheet, points, false, cv::Scalar(30, 170, 60), 1, cv::LINE_AA, 4);
  }
  if (run.skeletal) draw_skeletal(sheet, *run.skeletal, ts);
  return sheet;
}

// Every output but the manifest, each atomically: the inbetweens, the keys as edited, the onion
// sheet and, with a skeleton, key B's. Returns their records for the manifest.
nlohmann::json write_tween_outputs(const fs::path& out, const TweenRun& run, const std::vector<TracedInbetween>& frames,
                                   const std::vector<double>& ts) {
  nlohmann::json outputs = nlohmann::json::array();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const StrokeGraph& g = frames[i].graph;
    write_stroke_graph(out / numbered("tween", i, "json"), g);
    write_text_atomically(out / numbered("tween", i, "svg"), stroke_graph_svg(g));
    const auto& [scan_a, scan_b] = run.scans;
    write_image(out / numbered("tween", i, "png"), scan_a.empty() ? render_line_art(g) : draw_with_key_ink(frames[i], scan_a, scan_b, ts[i]));
    for (const char* ext : {"json", "svg", "png"})
      outputs.push_back({{"path", numbered("tween", i, ext)}, {"kind", std::string("inbetween ") + ext}, {"t", ts[i]}});
    outputs.back()["drawn_with"] = scan_a.empty() || frames[i].origins.empty() ? "strokes" : "scans' ink";
  }
  write_stroke_graph(out / "key_a.json", run.a);
  write_stroke_graph(out / "key_b.json", run.b);
  outputs.push_back({{"path", "key_a.json"}, {"kind", "key"}});
  outputs.push_back({{"path", "key_b.json"}, {"kind", "key"}});
  write_image(out / "onion.png", onion_sheet(run, frames, ts));
  outputs.push_back({{"path", "onion.png"}, {"kind", "preview"}});
  if (const auto* sk = run.skeletal) {
    write_json(out / "skeleton_b.json", tween::skeleton_json(sk->skeleton_b()));
    outputs.push_back({{"path", "skeleton_b.json"}, {"kind", sk->fitted_b() ? "skeleton (fitted)" : "skeleton"}});
  }
  return outputs;
}

// The strokes a chain (or a stretch of one) draws, in order.
std::vector<int> drawn_strokes(const kort::Chain& c) {
  std::vector<int> out;
  for (int s : c.segment_stroke)
    if (s >= 0 && (out.empty() || out.back() != s)) out.push_back(s);
  return out;
}

nlohmann::json chains_json(const kort::ChainGraph& g) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t c = 0; c < g.size(); ++c) {
    out.push_back({{"id", c}, {"strokes", g.chains()[c].strokes}, {"closed", g.closed(c)}, {"contour", g.contour(c)},
                   {"length_px", g.chains()[c].length()}});
  }
  return out;
}

// Kort's part of the manifest: both keys' chains, the matches with their animation paths, and
// the Metropolis assignment against the Hungarian algorithm's.
nlohmann::json kort_json(const kort::KortTween& tween, const kort::KortTweenOptions& o) {
  const kort::KortMatching& k = tween.matching();
  nlohmann::json matches = nlohmann::json::array();
  for (const kort::ChainMatch& m : k.matches()) {
    const kort::ChainPair p = k.pair(m);
    nlohmann::json paths = nlohmann::json::array();
    for (const auto& path : m.configuration.paths) {
      paths.push_back({{"alpha", path.alpha}, {"beta", path.beta}, {"control", {path.control.x, path.control.y}}, {"user", path.fixed}});
    }
    matches.push_back({{"round", m.round}, {"a", m.a}, {"b", m.b}, {"strokes_a", drawn_strokes(p.a())},
                       {"strokes_b", drawn_strokes(p.b())}, {"cost", m.cost}, {"reversed", m.configuration.reversed},
                       {"uncovered", p.uncovered(m.configuration)}, {"user", m.user}, {"paths", paths}});
  }
  const auto& r = k.report();
  nlohmann::json rules = nlohmann::json::array();
  for (const auto& rule : kort::kort_rules())
    if (std::find(o.matching.rules_off.begin(), o.matching.rules_off.end(), rule.name) == o.matching.rules_off.end()) rules.push_back(std::string(rule.name));
  return {{"chains_a", chains_json(k.graph_a())}, {"chains_b", chains_json(k.graph_b())}, {"chain_matches", matches},
          {"rules", rules}, {"seed", o.matching.seed}, {"translation_unit", r.translation_unit},
          {"translation_unit_from", o.matching.translation_scale ? "user" : "shot"},
          {"unassigned", o.unassigned == kort::Unassigned::fade ? "fade" : "hold"}, {"assignment", to_json(r)}};
}

// Every inbetween of the timing chart (summary.ts), timed into summary.tween_seconds.
template <class Tween>
std::vector<TracedInbetween> inbetweens_at(const Tween& tween, TweenJobSummary& summary) {
  const auto start = SteadyClock::now();
  std::vector<TracedInbetween> frames;
  for (double t : summary.ts) frames.push_back(tween.traced(t));
  summary.tween_seconds = seconds_since(start);
  return frames;
}

// The manifest's fields that both matchers write.
nlohmann::json manifest_base(const TweenJobOptions& o, const std::string& timing, const TweenJobSummary& s,
                             const nlohmann::json& outputs) {
  return {{"format", "celkit-tween-run"},
          {"key_a", o.key_a.string()}, {"key_b", o.key_b.string()}, {"edits", o.edits.string()},
          {"timing", timing}, {"t", s.ts},
          {"matcher", o.matcher == Matcher::kort ? "kort" : "betweenit"},
          {"strokes_a", s.strokes_a}, {"strokes_b", s.strokes_b}, {"matched", s.matched},
          {"match_seconds", s.match_seconds}, {"tween_seconds", s.tween_seconds},
          {"outputs", outputs}};
}

TweenJobSummary run_kort_job(const TweenJobOptions& o, PathModel paths, const tween::TweenEdits& edits, const std::string& timing,
                             const StrokeGraph& a, const StrokeGraph& b, TweenJobSummary summary) {
  if (!edits.breakdown_key.empty()) throw InputError(o.edits.string() + ": breakdown: a breakdown key needs --matcher betweenit");
  kort::KortTweenOptions options = kort_options(o.kort, edits, o.edits);
  options.linear = paths == PathModel::linear;
  options.skeletal = read_skeletons(o.skeleton_a, o.skeleton_b, a, edits, o.edits);
  options.matching.key_a = o.key_a.string(), options.matching.key_b = o.key_b.string();
  const auto start = SteadyClock::now();
  const kort::KortTween tween(a, b, options);
  summary.match_seconds = seconds_since(start);
  summary.strokes_a = a.strokes.size(), summary.strokes_b = b.strokes.size();
  for (const Stroke& s : a.strokes) summary.matched += tween.matching().partner_of_stroke(s.id).has_value();
  summary.traversals = 0;
  const std::vector<TracedInbetween> frames = inbetweens_at(tween, summary);

  const OutputLock lock(o.output);
  const EarlierOutputs earlier(o.output);
  summary.sheet = o.output / "onion.png";
  const nlohmann::json outputs = write_tween_outputs(o.output, {a, b, tween.trajectories(), tween.skeletal(), scans_of(o)}, frames, summary.ts);
  nlohmann::json manifest = manifest_base(o, timing, summary, outputs);
  manifest["path_model"] = options.skeletal ? "skeletal" : options.linear ? "linear" : "coons";
  manifest["kort"] = kort_json(tween, options);
  manifest["skeletal"] = tween.skeletal() ? skeletal_json(*tween.skeletal(), tween.skeletal_run_strokes()) : nlohmann::json(nullptr);
  write_json(o.output / "manifest.json", manifest);
  earlier.remove_unlisted(outputs);
  return summary;
}

}  // namespace

void check_matcher_paths(Matcher matcher, PathModel paths) {
  if (matcher == Matcher::betweenit && paths == PathModel::coons)
    throw InputError("--paths coons needs --matcher kort: Coons patches run between Kort's animation paths");
  if (matcher == Matcher::kort && paths == PathModel::spiral)
    throw InputError("--paths spiral needs --matcher betweenit: the spirals move BetweenIT's graph nodes (Kort's paths: coons or linear)");
}

kort::KortTweenOptions kort_options(kort::KortTweenOptions base, const tween::TweenEdits& edits, const fs::path& edits_path) {
  kort::KortOptions& m = base.matching;
  m.groups_a = edits.groups_a, m.groups_b = edits.groups_b, m.rules_off = edits.rules_off;
  m.paths = edits.paths, m.remove_paths = edits.remove_paths;
  if (!edits_path.empty()) m.source = edits_path.string();
  return base;
}

PathModel default_paths(Matcher matcher) { return matcher == Matcher::kort ? PathModel::coons : PathModel::spiral; }

TweenJobSummary run_tween_job(const TweenJobOptions& o) {
  const PathModel paths = o.paths.value_or(default_paths(o.matcher));
  check_matcher_paths(o.matcher, paths);
  if ((o.paths || o.tween.linear) && !o.skeleton_a.empty())
    throw InputError("--paths or --linear, and --skeleton-a, each choose how the strokes move: give one (with a skeleton, by skeletal interpolation)");
  TweenJobSummary summary;
  const tween::TweenEdits edits = o.edits.empty() ? tween::TweenEdits{} : tween::read_tween_edits(o.edits);
  const std::string timing = !o.timing.empty() ? o.timing : !edits.timing.empty() ? edits.timing : "even:3";
  summary.ts = parse_timing(timing);
  const StrokeGraph a = read_tween_key(o.key_a), b = read_tween_key(o.key_b);
  if (a.width != b.width || a.height != b.height) {
    throw InputError(o.key_b.string() + ": " + std::to_string(b.width) + "x" + std::to_string(b.height) + ", but " +
                     o.key_a.string() + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                     " (the keys must have one size)");
  }
  if (o.matcher == Matcher::kort) return run_kort_job(o, paths, edits, timing, a, b, std::move(summary));
  const std::optional<StrokeGraph> breakdown = read_breakdown_key(edits, a);
  tween::TweenOptions options = o.tween;
  options.linear = options.linear || paths == PathModel::linear;
  options.skeletal = read_skeletons(o.skeleton_a, o.skeleton_b, a, edits, o.edits);
  const auto start = SteadyClock::now();
  const tween::SegmentedTween tween(a, b, options, edits, breakdown ? &*breakdown : nullptr);
  summary.match_seconds = seconds_since(start);
  summary.strokes_a = a.strokes.size(), summary.strokes_b = b.strokes.size();
  summary.matched = tween.direct().matching().matches().size();
  summary.traversals = tween.direct().matching().traversals();

  const std::vector<TracedInbetween> frames = inbetweens_at(tween, summary);

  const OutputLock lock(o.output);
  const EarlierOutputs earlier(o.output);
  summary.sheet = o.output / "onion.png";
  const auto* sk = tween.direct().skeletal();
  const nlohmann::json outputs =
      write_tween_outputs(o.output, {tween.key_a(), tween.key_b(), tween.trajectories(), sk, scans_of(o)},
                          frames, summary.ts);
  double error = 0;
  for (const auto& m : tween.direct().matching().matches()) error += m.error;
  nlohmann::json manifest = manifest_base(o, timing, summary, outputs);
  const cv::Matx23d& g = tween.direct().matching().global_motion();
  manifest["traversals"] = summary.traversals;
  manifest["global_motion"] = {{g(0, 0), g(0, 1), g(0, 2)}, {g(1, 0), g(1, 1), g(1, 2)}};
  manifest["mean_similarity_error"] = summary.matched ? error / summary.matched : 0.0;
  manifest["unmatched"] = "held from the nearer key (key A's before t = 1/2, key B's from t = 1/2)";
  manifest["path_model"] = options.skeletal ? "skeletal" : options.linear ? "linear" : "spirals";
  std::vector<int> strokes;
  for (const auto& m : tween.direct().matching().matches()) strokes.push_back(m.a);
  manifest["skeletal"] = sk ? skeletal_json(*sk, strokes) : nlohmann::json(nullptr);
  write_json(o.output / "manifest.json", manifest);
  earlier.remove_unlisted(outputs);
  return summary;
}

}  // namespace celkit::pipeline
