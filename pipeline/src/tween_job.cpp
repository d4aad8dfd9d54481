#include <celkit/pipeline/tween_job.h>


#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/stopwatch.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/core/timing.h>
#include <celkit/pipeline/output_names.h>
#include <celkit/pipeline/tween_keys.h>
#include <celkit/tween/segmented_tween.h>
#include <celkit/tween/tween_edits.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

// Keys and inbetweens drawn over one another on white, then every trajectory on top.
cv::Mat onion_sheet(const tween::SegmentedTween& tween, const std::vector<StrokeGraph>& frames) {
  const StrokeGraph& a = tween.key_a();
  cv::Mat sheet(a.height, a.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto paint = [&](const StrokeGraph& g, cv::Scalar colour) {
    sheet.setTo(colour, render_strokes(g, sheet.size()));
  };
  paint(tween.key_a(), {120, 160, 235});
  paint(tween.key_b(), {235, 130, 120});
  for (const auto& frame : frames) paint(frame, {90, 90, 90});
  for (const auto& path : tween.trajectories()) {
    std::vector<cv::Point> points;
    for (const auto& p : path) points.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));
    cv::polylines(sheet, points, false, cv::Scalar(30, 170, 60), 1, cv::LINE_AA, 4);
  }
  return sheet;
}

}  // namespace

TweenJobSummary run_tween_job(const TweenJobOptions& o) {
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
  const std::optional<StrokeGraph> breakdown = read_breakdown_key(edits, a);
  auto start = SteadyClock::now();
  const tween::SegmentedTween tween(a, b, o.tween, edits, breakdown ? &*breakdown : nullptr);
  summary.match_seconds = seconds_since(start);
  summary.strokes_a = a.strokes.size(), summary.strokes_b = b.strokes.size();
  summary.matched = tween.direct().matching().matches().size();
  summary.traversals = tween.direct().matching().traversals();

  start = SteadyClock::now();
  std::vector<StrokeGraph> frames;
  for (double t : summary.ts) frames.push_back(tween.at(t));
  summary.tween_seconds = seconds_since(start);

  fs::create_directories(o.output);
  nlohmann::json outputs = nlohmann::json::array();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    write_stroke_graph(o.output / numbered("tween", i, "json"), frames[i]);
    write_text_atomically(o.output / numbered("tween", i, "svg"), stroke_graph_svg(frames[i]));
    write_image(o.output / numbered("tween", i, "png"), render_line_art(frames[i]));
    for (const char* ext : {"json", "svg", "png"})
      outputs.push_back({{"path", numbered("tween", i, ext)}, {"kind", std::string("inbetween ") + ext}, {"t", summary.ts[i]}});
  }
  write_stroke_graph(o.output / "key_a.json", tween.key_a());
  write_stroke_graph(o.output / "key_b.json", tween.key_b());
  outputs.push_back({{"path", "key_a.json"}, {"kind", "key"}});
  outputs.push_back({{"path", "key_b.json"}, {"kind", "key"}});
  summary.sheet = o.output / "onion.png";
  write_image(summary.sheet, onion_sheet(tween, frames));
  outputs.push_back({{"path", "onion.png"}, {"kind", "preview"}});
  double error = 0;
  for (const auto& m : tween.direct().matching().matches()) error += m.error;
  write_json(o.output / "manifest.json",
             {{"format", "celkit-tween-run"},
              {"key_a", o.key_a.string()}, {"key_b", o.key_b.string()}, {"edits", o.edits.string()},
              {"timing", timing}, {"t", summary.ts},
              {"strokes_a", summary.strokes_a}, {"strokes_b", summary.strokes_b}, {"matched", summary.matched},
              {"traversals", summary.traversals},
              {"global_motion", [&] {
                 const cv::Matx23d& g = tween.direct().matching().global_motion();
                 return nlohmann::json{{g(0, 0), g(0, 1), g(0, 2)}, {g(1, 0), g(1, 1), g(1, 2)}};
               }()},
              {"mean_similarity_error", summary.matched ? error / summary.matched : 0.0},
              {"unmatched", "held from the nearer key (key A's before t = 1/2, key B's from t = 1/2)"},
              {"match_seconds", summary.match_seconds}, {"tween_seconds", summary.tween_seconds},
              {"outputs", outputs}});
  return summary;
}

}  // namespace celkit::pipeline
