#include <celkit/pipeline/evaluate_vectorization_set.h>

#include <algorithm>
#include <utility>

#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include <celkit/core/error.h>
#include <celkit/core/frame_sequence.h>
#include <celkit/core/median.h>

namespace celkit::pipeline {

VectorizationSet compare_vectorization_set(const std::filesystem::path& scans, const std::filesystem::path& truths,
                                           const VectorizationEvalOptions& options) {
  if (!options.graph.empty()) throw InputError(options.graph.string() + ": a graph is one key's; over folders each scan is vectorized");
  if (!std::filesystem::is_directory(truths)) throw InputError(truths.string() + ": not a folder of SVG truths");
  VectorizationSet set;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> pairs;
  for (const auto& scan : list_frames(scans)) {
    const auto svg = truths / (scan.stem().string() + ".svg");
    if (std::filesystem::is_regular_file(svg))
      pairs.emplace_back(scan, svg);
    else
      set.without_truth.push_back(scan);
  }
  if (pairs.empty()) throw InputError(scans.string() + ": no scan has an SVG of its stem in " + truths.string());
  set.keys.resize(pairs.size());
  tbb::parallel_for(std::size_t{0}, pairs.size(), [&](std::size_t k) {
    set.keys[k] = compare_vectorization(pairs[k].first, pairs[k].second, options);
  });
  return set;
}

std::vector<std::pair<std::string, double>> celkit_figures(const VectorizationComparison& key) {
  const VectorScores& s = key.methods[0].scores;
  const InkScores& ink = key.ink[0].scores;
  return {{"junction_f1", s.junction_f1()},
          {"line_ratio", s.line_ratio()},
          {"line_purity", s.line_purity},
          {"chamfer_to_truth_px", s.chamfer_to_truth},
          {"chamfer_from_truth_px", s.chamfer_from_truth},
          {"ink_iou", ink.iou},
          {"redraw_chamfer_x1e5", ink.redraw_chamfer},
          {"redraw_marks_chamfer_x1e5", ink.redraw_marks_chamfer}};
}

std::vector<Spread> celkit_spread(const VectorizationSet& set) {
  std::vector<std::vector<std::pair<std::string, double>>> figures;
  for (const auto& key : set.keys) figures.push_back(celkit_figures(key));
  std::vector<Spread> out;
  for (std::size_t f = 0; !figures.empty() && f < figures.front().size(); ++f) {
    std::vector<double> v;
    for (const auto& key : figures) v.push_back(key[f].second);
    const auto [least, greatest] = std::minmax_element(v.begin(), v.end());
    out.push_back({figures.front()[f].first, 0, *least, *greatest});
    out.back().median = upper_median(std::move(v));
  }
  return out;
}

nlohmann::json to_json(const VectorizationSet& set) {
  nlohmann::json doc = {{"keys", nlohmann::json::array()}, {"without_truth", nlohmann::json::array()},
                        {"spread", nlohmann::json::array()}};
  for (const auto& c : set.keys) doc["keys"].push_back(to_json(c));
  for (const auto& p : set.without_truth) doc["without_truth"].push_back(p.string());
  for (const auto& s : celkit_spread(set))
    doc["spread"].push_back({{"figure", s.figure}, {"median", s.median}, {"min", s.min}, {"max", s.max}});
  return doc;
}

}  // namespace celkit::pipeline
