#pragma once
// How right a matcher's stroke correspondence is, independent of any rendering: each key's
// strokes get the true stroke id of the label image under them (the majority along the stroke,
// each point taking the nearest labelled pixel within kLabelReach px), and a match of a key A
// stroke is right when its partner's true id is the same. Precision: right matches over the
// matches of labelled strokes. Recall: right matches over the labelled strokes of key A whose
// id some labelled stroke of key B has. Kort's matcher matches chains: a stroke's partner is
// key B's stroke that most of its length maps onto (KortMatching::partner_of_stroke).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <opencv2/core/mat.hpp>

#include <celkit/core/stroke_graph.h>
#include <celkit/kort/kort_matching.h>

namespace celkit::pipeline {

inline constexpr int kLabelReach = 3;

// A label image's value per pixel: grey (8 or 16 bit) as it is, colour as 0xRRGGBB; 0 is
// unlabelled. Throws InputError naming the file if it is not of the given size.
cv::Mat read_stroke_labels(const std::filesystem::path& path, cv::Size size);

// Per stroke of the graph (by index), its true id, or 0 where no label lies under it.
std::vector<int> stroke_labels(const StrokeGraph& graph, const cv::Mat& labels);

struct MatcherScore {
  std::string matcher;
  std::size_t labelled = 0, possible = 0, matched = 0, right = 0;
  double precision = 0, recall = 0, seconds = 0;
};

struct MatchComparison {
  std::filesystem::path key_a, key_b;
  std::size_t strokes_a = 0, strokes_b = 0, chains_a = 0, chains_b = 0;
  std::vector<MatcherScore> matchers;  // Kort, CTA with the proximity term, CTA with E alone
  kort::KortMatching::Report kort;     // Metropolis against the Hungarian algorithm
};

// The keys as read_tween_key reads them. Throws InputError naming the file at fault.
MatchComparison compare_matchers(const std::filesystem::path& key_a, const std::filesystem::path& key_b,
                                 const std::filesystem::path& labels_a, const std::filesystem::path& labels_b,
                                 const kort::KortOptions& kort = {});

nlohmann::json to_json(const MatchComparison& comparison);
// Kort's assignment report, as eval match and the tween manifest write it: {"allowed_pairs", ...,
// "residual_motion_px", "translation_unit"}.
nlohmann::json to_json(const kort::KortMatching::Report& report);

}  // namespace celkit::pipeline
