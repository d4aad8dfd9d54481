#include <celkit/pipeline/evaluate_repair.h>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/core/rgba.h>
#include <celkit/core/stopwatch.h>

namespace celkit::pipeline {
namespace fs = std::filesystem;
namespace {

// The true frame, premultiplied RGBA CV_32FC4 (see the header), or empty if there is none.
cv::Mat true_frame(const CharacterLibrary& library, int i, const fs::path& truth) {
  const fs::path path = truth / (library.stem(i) + ".png");
  if (!fs::is_regular_file(path)) return {};
  const cv::Mat image = read_image(path);
  if (image.size() != library.frame_size())
    throw InputError(path.string() + ": not the library's frame size");
  if (image.channels() == 4) return premultiply(straight_rgba(image));
  const fs::path scan = library.frames()[i].input;
  cv::Mat colour = straight_rgba(fs::is_regular_file(scan) ? read_image(scan) : library.cutout(i));
  if (colour.size() != image.size()) throw InputError(scan.string() + ": not the library's frame size");
  cv::Mat alpha;
  mask_from_image(image).convertTo(alpha, CV_32F, 1.0 / 255);
  cv::insertChannel(alpha, colour, 3);
  return premultiply(colour);
}

}  // namespace

RepairComparison compare_repair(const fs::path& library_path, const fs::path& truth, const std::vector<std::string>& frames,
                                const RasterInbetweenOptions& options, int weave_window) {
  const CharacterLibrary library(library_path);
  if (frames.empty()) throw InputError("eval repair: name the frames to treat as damaged");
  std::vector<int> damaged;
  for (const std::string& stem : frames) {
    const int i = library.find(stem);
    if (i < 0) throw InputError((library_path / "manifest.json").string() + ": no frame " + stem + " in the library");
    damaged.push_back(i);
  }
  const std::vector<RepairSource> sources = repair_sources(library, damaged, weave_window);
  for (const RepairSource& s : sources)
    if (s.b < 0) throw InputError("eval repair: " + library.stem(s.frame) + " has a good frame on one side only");
  const auto start = SteadyClock::now();
  const std::vector<RepairedFrame> repaired = repair_frames(library, sources, options);
  RepairComparison c;
  c.seconds = seconds_since(start);
  for (const RepairedFrame& r : repaired) {
    const cv::Mat t = true_frame(library, r.source.frame, truth);
    if (t.empty()) continue;  // damaged with the others, but not scored
    FrameRepairScores f{library.stem(r.source.frame), library.stem(r.source.a), library.stem(r.source.b), r.source.t, {}};
    f.methods.push_back({"celkit", score_inbetween(premultiply(straight_rgba(r.rgba)), t)});
    for (auto& b : score_baselines(library.cutout(r.source.a), library.cutout(r.source.b), t, r.source.t))
      f.methods.push_back(std::move(b));
    c.frames.push_back(std::move(f));
  }
  if (c.frames.empty()) throw InputError(truth.string() + ": no true frame for any of the frames named");
  c.mean = c.frames.front().methods;
  for (std::size_t m = 0; m < c.mean.size(); ++m) {
    InbetweenScores& s = c.mean[m].scores;
    s = {};
    for (const auto& f : c.frames) {
      s.iou += f.methods[m].scores.iou / c.frames.size(), s.psnr += f.methods[m].scores.psnr / c.frames.size();
      s.ssim += f.methods[m].scores.ssim / c.frames.size();
      s.edge_chamfer += f.methods[m].scores.edge_chamfer / c.frames.size();
    }
  }
  return c;
}

nlohmann::json to_json(const RepairComparison& c) {
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& f : c.frames)
    frames.push_back({{"stem", f.stem}, {"a", f.a}, {"b", f.b}, {"t", f.t}, {"methods", to_json(f.methods)}});
  return {{"frames", frames}, {"mean", to_json(c.mean)}, {"seconds", c.seconds}};
}

}  // namespace celkit::pipeline
