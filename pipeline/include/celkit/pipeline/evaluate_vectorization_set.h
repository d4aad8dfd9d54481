#pragma once
// `celkit eval vectorize` over folders: every scan with the SVG of its stem in the truth folder,
// each scored as compare_vectorization() does, and the spread of celkit's figures over them
// (issue 13: "report the spread over every key you have, not the best one").
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <celkit/pipeline/evaluate_vectorization.h>

namespace celkit::pipeline {

struct VectorizationSet {
  std::vector<VectorizationComparison> keys;          // in the scans' name order
  std::vector<std::filesystem::path> without_truth;  // scans with no SVG of their stem
};

// The scans are list_frames(scans); each is vectorized now (options.graph must be empty). Keys
// are scored in parallel. Throws InputError if no scan has a truth, or as compare_vectorization.
VectorizationSet compare_vectorization_set(const std::filesystem::path& scans, const std::filesystem::path& truths,
                                           const VectorizationEvalOptions& options = {});

// The median (upper, for an even count), least and greatest of one of celkit's figures.
struct Spread {
  std::string figure;
  double median = 0, min = 0, max = 0;
};

// celkit's figures of one key, by name: junction F1, lines per true stroke, line purity,
// centreline Chamfer to and from the truth (px), ink IoU, the redraw's AnimeInbet Chamfer
// distance against the scan and against its marks (x1e5), in that order.
std::vector<std::pair<std::string, double>> celkit_figures(const VectorizationComparison& key);

// Each of celkit_figures over the keys, in its order. Empty without keys.
std::vector<Spread> celkit_spread(const VectorizationSet& set);

// {"keys": [to_json(comparison)...], "without_truth": [...], "spread": [{"figure", "median", "min", "max"}]}
nlohmann::json to_json(const VectorizationSet& set);

}  // namespace celkit::pipeline
