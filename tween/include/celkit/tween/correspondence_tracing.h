#pragma once
// Stroke matching between two keys (BetweenIT Sec. 3.2): the correspondence tracing algorithm
// (CTA) grows a seed pair of matched strokes over both stroke graphs at once, depth first,
// pairing the strokes around corresponding nodes in their counter-clockwise order, and stops
// where the connectivity differs (nodes of different degree) or the strokes are dissimilar
// (E >= T_E). Automatic seeding takes the most similar pair among the strokes not yet matched,
// traces from it, and repeats until no pair with E < T_E is left.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/core/polyline.h>
#include <celkit/core/stroke_graph.h>
#include <celkit/tween/stroke_similarity.h>

namespace celkit::tween {

struct StrokeMatch {
  int a = 0, b = 0;       // stroke ids in key A and key B
  bool reversed = false;  // B's stroke runs the other way: its `to` end matches A's `from`
  double error = 0;       // E, plus the proximity term
};

struct MatchingOptions {
  double threshold = kSimilarityThreshold;  // T_E
  // Weight of stroke_displacement added to E. 0 is the paper's E alone, which ignores where the
  // strokes are: on real scans it matched nearly every stroke to some far-away look-alike. The
  // displacement is measured after the keys' global motion: the similarity transform (RANSAC)
  // that carries the mutually most similar, distinctive stroke pairs of A onto B, unless it would
  // scale the drawing by more than 2 either way or turn it by more than a quarter turn
  // (look-alikes agreeing by chance: then none, and the keys are taken as unmoved).
  double proximity = 1.0;
  std::vector<std::pair<int, int>> seeds;   // user seeds (stroke ids in A, B), traced first, in order
  std::vector<int> removed_a, removed_b;    // strokes never to be matched (removed matches)
  std::vector<cv::Point2d> lasso;           // if 3 or more points: only strokes inside this polygon
                                            // (half their points or more, in either key) take part
  bool automatic = true;                    // after the seeds, seed automatically until none is left
  // Where a point of a key A stroke (by id) is expected on key B: when set, the proximity term
  // is measured after this motion instead of the global one (a skeleton carries each stroke by
  // its bones, so that a limb that swings still finds its own strokes).
  std::function<cv::Point2d(int stroke_a, cv::Point2d)> carry;
};

// The paper's E of every pair of strokes of two keys, both ways: entry 2 (i nb + j) + reversed for
// stroke indices i in key A and j in key B (infinite where the lengths alone rule the pair out).
using SimilarityTable = std::shared_ptr<const std::vector<double>>;

class StrokeMatching {
 public:
  // Throws InputError for a seed naming an unknown stroke. `same_keys`, if given, is the table of
  // an earlier matching of these keys with the same threshold, whose allowed strokes include
  // this one's: it is shared rather than computed again (the skeleton's guided rounds).
  StrokeMatching(const StrokeGraph& a, const StrokeGraph& b, const MatchingOptions& options = {},
                 SimilarityTable same_keys = {});

  const std::vector<StrokeMatch>& matches() const { return matches_; }
  std::optional<StrokeMatch> match_of_a(int stroke_a) const;
  std::optional<StrokeMatch> match_of_b(int stroke_b) const;
  int traversals() const { return traversals_; }  // CTA runs (seeds, given or automatic)
  const cv::Matx23d& global_motion() const { return global_motion_; }  // A -> B, pixels
  bool global_motion_found() const { return global_motion_found_; }  // else the identity, by default
  // What the matching costs: each match's error, and T_E for each allowed stroke of either key
  // left unmatched, half for each key (what a match at the threshold would cost the pair).
  double cost() const;
  const SimilarityTable& similarities() const { return similarity_; }

 private:
  void trace(int seed_a, int seed_b);
  bool try_match(int sa, int sb, bool reversed);
  void compute_similarities();
  double similarity(int sa, int sb, bool reversed) const;  // the paper's E, by stroke index
  double error(int sa, int sb, bool reversed) const;       // E plus the proximity term
  void estimate_global_motion();

  const StrokeGraph& a_;
  const StrokeGraph& b_;
  MatchingOptions options_;
  std::vector<int> match_a_, match_b_;  // by stroke index: index of the match, or -1
  std::vector<bool> allowed_a_, allowed_b_;
  std::vector<StrokeShape> shapes_a_, shapes_b_;
  std::vector<StrokeShape> placed_a_;             // A's shapes carried to key B, for the proximity term
  std::map<int, std::size_t> index_a_, index_b_;  // stroke id -> index
  SimilarityTable similarity_;
  std::vector<StrokeMatch> matches_;
  int traversals_ = 0;
  cv::Matx23d global_motion_ = cv::Matx23d(1, 0, 0, 0, 1, 0);
  bool global_motion_found_ = false;
};

}  // namespace celkit::tween
