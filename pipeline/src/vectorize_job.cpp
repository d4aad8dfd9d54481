#include <celkit/pipeline/vectorize_job.h>

#include <optional>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/atomic_write.h>
#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/output_lock.h>
#include <celkit/core/stopwatch.h>
#include <celkit/pipeline/layer_preview.h>
#include <celkit/pipeline/preview.h>
#include <celkit/pipeline/earlier_outputs.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;

cv::Mat stroke_overlay(const cv::Mat& scan, const StrokeGraph& graph) {
  cv::Mat picture = to_display(scan);
  cv::addWeighted(picture, 0.35, cv::Mat(picture.size(), picture.type(), cv::Scalar(255, 255, 255)), 0.65, 0, picture);
  for (const auto& s : graph.strokes) draw_polylines(picture, {stroke_polyline(s)}, layer_colour(s.id + 1), 1, false);
  for (const auto& n : graph.nodes) {
    const cv::Scalar colour = n.is_junction() ? cv::Scalar(220, 30, 30)
                              : n.is_end()    ? cv::Scalar(30, 80, 220)
                                              : cv::Scalar(20, 160, 60);
    cv::circle(picture, cv::Point(cvRound(n.position.x), cvRound(n.position.y)), 3, colour, 1, cv::LINE_AA);
  }
  return picture;
}

std::vector<VectorizedScan> run_vectorize_job(const VectorizeJobOptions& o) {
  if (o.scans.empty()) throw InputError("vectorize: no scan given");
  const bool single = o.output.extension() == ".json";
  if (single && o.scans.size() != 1) {
    throw InputError(o.output.string() + ": a .json output takes one scan, got " + std::to_string(o.scans.size()) +
                     " (give a folder instead)");
  }
  std::vector<VectorizedScan> done;
  std::optional<OutputLock> lock;  // a folder is locked from its first write (output_lock.h)
  std::optional<EarlierOutputs> earlier;
  nlohmann::json outputs = nlohmann::json::array();
  for (std::size_t i = 0; i < o.scans.size(); ++i) {
    const fs::path& scan = o.scans[i];
    const auto start = SteadyClock::now();
    const cv::Mat image = read_image(scan);
    if (static_cast<double>(image.total()) > kMaxVectorizePixels) {
      throw InputError(scan.string() + ": " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                       " is over the 100-megapixel limit for vectorizing; scale it down first");
    }
    StrokeGraph graph;
    VectorizedScan r;
    try {
      graph = vectorize::vectorize_image(image, o.vectorize, &r.report);
    } catch (const InputError& e) {
      throw InputError(scan.string() + ": " + e.what());
    }
    r.scan = scan;
    const fs::path base = single ? o.output.parent_path() / o.output.stem() : o.output / scan.stem();
    r.graph = single ? o.output : fs::path(base.string() + ".json");
    r.svg = base.string() + ".svg";
    r.overlay = base.string() + "_overlay.png";
    if (!single && !lock) lock.emplace(o.output), earlier.emplace(o.output);
    write_stroke_graph(r.graph, graph);
    write_text_atomically(r.svg, stroke_graph_svg(graph));
    write_image(r.overlay, stroke_overlay(image, graph));
    r.strokes = graph.strokes.size();
    r.lines = graph.chains.size();
    for (const auto& n : graph.nodes) {
      r.junctions += n.is_junction();
      r.ends += n.is_end();
      r.corners += n.is_corner();
    }
    r.seconds = seconds_since(start);
    for (const auto& [path, kind] : {std::pair{r.graph, "stroke graph"}, {r.svg, "stroke graph svg"}, {r.overlay, "preview"}}) {
      outputs.push_back({{"path", single ? path.filename().string() : fs::relative(path, o.output).string()},
                         {"kind", kind}, {"scan", scan.string()},
                         {"consolidated", r.report.consolidated}, {"line_width_px", r.report.line_width},
                         {"faint_marks", r.report.faint_marks}});
    }
    done.push_back(r);
    o.progress(i + 1, o.scans.size());
  }
  if (!single) write_json(o.output / "manifest.json", {{"format", "celkit-vectorize-run"}, {"outputs", outputs}});
  if (earlier) earlier->remove_unlisted(outputs);
  return done;
}

}  // namespace celkit::pipeline
