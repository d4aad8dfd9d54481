#include <celkit/pipeline/evaluate_match.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/stopwatch.h>
#include <celkit/pipeline/tween_keys.h>
#include <celkit/tween/correspondence_tracing.h>

namespace celkit::pipeline {
namespace {

// The label of the labelled pixel nearest p within kLabelReach, or 0.
int label_near(const cv::Mat& labels, cv::Point2d p) {
  const int cx = static_cast<int>(std::lround(p.x)), cy = static_cast<int>(std::lround(p.y));
  int best = 0;
  double best_d = kLabelReach * kLabelReach + 1;
  for (int y = std::max(0, cy - kLabelReach); y <= std::min(labels.rows - 1, cy + kLabelReach); ++y) {
    for (int x = std::max(0, cx - kLabelReach); x <= std::min(labels.cols - 1, cx + kLabelReach); ++x) {
      const int v = labels.at<int>(y, x);
      const double d = (x - p.x) * (x - p.x) + (y - p.y) * (y - p.y);
      if (v != 0 && d < best_d) best_d = d, best = v;
    }
  }
  return best;
}

MatcherScore score(const std::string& name, const StrokeGraph& a, const std::vector<int>& truth_a,
                   const std::map<int, int>& label_of_b, const std::set<int>& labels_in_b,
                   const std::function<std::optional<int>(int)>& partner, double seconds) {
  MatcherScore s;
  s.matcher = name, s.seconds = seconds;
  for (std::size_t i = 0; i < a.strokes.size(); ++i) {
    if (truth_a[i] == 0) continue;
    ++s.labelled;
    s.possible += labels_in_b.count(truth_a[i]);
    const std::optional<int> b = partner(a.strokes[i].id);
    if (!b || label_of_b.at(*b) == 0) continue;
    ++s.matched;
    s.right += label_of_b.at(*b) == truth_a[i];
  }
  s.precision = s.matched ? static_cast<double>(s.right) / s.matched : 0;
  s.recall = s.possible ? static_cast<double>(s.right) / s.possible : 0;
  return s;
}

}  // namespace

cv::Mat read_stroke_labels(const std::filesystem::path& path, cv::Size size) {
  const cv::Mat image = read_image(path);
  if (image.size() != size) {
    throw InputError(path.string() + ": the labels are " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                     ", the key " + std::to_string(size.width) + "x" + std::to_string(size.height));
  }
  if (image.depth() == CV_32F) throw InputError(path.string() + ": stroke labels must be 8- or 16-bit integers, not float");
  cv::Mat labels(image.size(), CV_32S, cv::Scalar(0));
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      if (image.channels() <= 2) {
        labels.at<int>(y, x) = image.depth() == CV_16U ? image.ptr<std::uint16_t>(y)[x * image.channels()]
                                                       : image.ptr<std::uint8_t>(y)[x * image.channels()];
        continue;
      }
      const int c = image.channels();
      const auto v = [&](int k) { return image.depth() == CV_16U ? image.ptr<std::uint16_t>(y)[x * c + k] >> 8 : image.ptr<std::uint8_t>(y)[x * c + k]; };
      labels.at<int>(y, x) = v(0) << 16 | v(1) << 8 | v(2);
    }
  }
  return labels;
}

std::vector<int> stroke_labels(const StrokeGraph& graph, const cv::Mat& labels) {
  std::vector<int> out;
  for (const Stroke& s : graph.strokes) {
    const Polyline line = stroke_polyline(s);
    const int count = std::max(2, static_cast<int>(std::ceil(arc_length(line))) + 1);
    std::map<int, int> votes;
    for (const cv::Point2d& p : resample(line, count)) ++votes[label_near(labels, p)];
    votes.erase(0);
    out.push_back(votes.empty() ? 0 : std::max_element(votes.begin(), votes.end(), [](auto& l, auto& r) { return l.second < r.second; })->first);
  }
  return out;
}

MatchComparison compare_matchers(const std::filesystem::path& key_a, const std::filesystem::path& key_b,
                                 const std::filesystem::path& labels_a, const std::filesystem::path& labels_b,
                                 const kort::KortOptions& kort_options) {
  const StrokeGraph a = read_tween_key(key_a), b = read_tween_key(key_b);
  const std::vector<int> truth_a = stroke_labels(a, read_stroke_labels(labels_a, {a.width, a.height}));
  const std::vector<int> truth_b = stroke_labels(b, read_stroke_labels(labels_b, {b.width, b.height}));
  std::map<int, int> label_of_b;
  std::set<int> labels_in_b;
  for (std::size_t i = 0; i < b.strokes.size(); ++i) {
    label_of_b[b.strokes[i].id] = truth_b[i];
    if (truth_b[i] != 0) labels_in_b.insert(truth_b[i]);
  }
  MatchComparison c;
  c.key_a = key_a, c.key_b = key_b, c.strokes_a = a.strokes.size(), c.strokes_b = b.strokes.size();
  auto start = SteadyClock::now();
  kort::KortOptions named = kort_options;
  named.key_a = key_a.string(), named.key_b = key_b.string();
  const kort::KortMatching kort(a, b, named);
  const double kort_seconds = seconds_since(start);
  c.chains_a = kort.graph_a().size(), c.chains_b = kort.graph_b().size(), c.kort = kort.report();
  c.matchers.push_back(score("kort", a, truth_a, label_of_b, labels_in_b, [&](int s) { return kort.partner_of_stroke(s); }, kort_seconds));
  for (const auto& [name, proximity] : {std::pair{"cta (proximity)", 1.0}, std::pair{"cta (E alone)", 0.0}}) {
    tween::MatchingOptions o;
    o.proximity = proximity;
    start = SteadyClock::now();
    const tween::StrokeMatching cta(a, b, o);
    const double seconds = seconds_since(start);
    c.matchers.push_back(score(name, a, truth_a, label_of_b, labels_in_b, [&](int s) -> std::optional<int> {
      const auto m = cta.match_of_a(s);
      return m ? std::optional<int>(m->b) : std::nullopt;
    }, seconds));
  }
  return c;
}

nlohmann::json to_json(const kort::KortMatching::Report& r) {
  return {{"allowed_pairs", r.allowed}, {"forbidden_pairs", r.forbidden}, {"optimised_pairs", r.optimised},
          {"metropolis_cost", r.metropolis_cost}, {"metropolis_matched", r.metropolis_matched},
          {"hungarian_cost", r.hungarian_cost}, {"hungarian_matched", r.hungarian_matched},
          {"hungarian_incompatible_pairs", r.hungarian_incompatible}, {"agreeing", r.agreeing}, {"rounds", r.rounds},
          {"later_rounds_matched", r.later_rounds_matched}, {"residual_motion_px", r.residual_motion_px},
          {"translation_unit", r.translation_unit}};
}

nlohmann::json to_json(const MatchComparison& c) {
  nlohmann::json rows = nlohmann::json::array();
  for (const MatcherScore& s : c.matchers) {
    rows.push_back({{"matcher", s.matcher}, {"labelled", s.labelled}, {"possible", s.possible}, {"matched", s.matched},
                    {"right", s.right}, {"precision", s.precision}, {"recall", s.recall}, {"seconds", s.seconds}});
  }
  return {{"key_a", c.key_a.string()}, {"key_b", c.key_b.string()}, {"strokes_a", c.strokes_a}, {"strokes_b", c.strokes_b},
          {"chains_a", c.chains_a}, {"chains_b", c.chains_b}, {"matchers", rows}, {"kort_assignment", to_json(c.kort)}};
}

}  // namespace celkit::pipeline
