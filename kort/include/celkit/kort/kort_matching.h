#pragma once
// Kort's matcher (Sec. 5.7, steps 1-4): both keys grouped into stroke chain graphs (Sec. 5.1-5.2),
// the assignments the rules forbid found (Sec. 5.3), the best animation paths of every pair
// worth trying (Sec. 5.4), and the lowest-cost allowed set of assignments (Sec. 5.5). Chains
// without a partner stay unassigned. The user's paths (Sec. 4) force their assignment and stay
// in its configuration; removed paths are taken out afterwards. Then the matching runs again on
// what is left (Sec. 4's restart "on the strokes still unassigned"): the unassigned chains and
// the uncovered stretches of matched ones, as chains of their own; up to `rounds` rounds.
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/core/polyline.h>
#include <celkit/core/stroke_graph.h>
#include <celkit/kort/assignment.h>
#include <celkit/kort/chain_graph.h>
#include <celkit/kort/configuration_search.h>
#include <celkit/kort/rules.h>

namespace celkit::kort {

// A key of more chains than this is refused: the matcher's tables grow as the product of the
// keys' chain counts and the exact assignment as the cube of their sum; a drawn key has hundreds.
inline constexpr std::size_t kMaxKortChains = 1500;

struct KortOptions {
  GroupingOptions grouping;
  SearchOptions search;
  std::vector<std::string> rules_off;                // rule names (rules.h)
  std::vector<std::vector<int>> groups_a, groups_b;  // user groups of chain ids, per key
  std::vector<Polyline> paths;         // drawn paths: from a point of key A to a point of key B
  std::vector<cv::Point2d> remove_paths;  // the animation path nearest each point is removed
  double remove_reach_px = 25;         // ... if it passes this near
  int candidates = 4;                  // partners per chain whose configuration is optimised
  double unassigned_cost = 1.0;        // per chain left without a partner
  // The length translation is measured in (a match of two chains costs less than leaving both
  // unassigned while they move less than about this), of the canvas diagonal. By default the
  // shot's own: motion_factor times the motion_quantile of residual_motion (shot_motion.h),
  // within [min_translation_scale, max_translation_scale]; a drawing held still is 1 %.
  std::optional<double> translation_scale;
  double motion_quantile = 0.95, motion_factor = 1.5;
  double min_translation_scale = 0.01, max_translation_scale = 0.15;
  double min_translation_scale_px = 8; // a pair's mean chain length, if shorter, but not below this
  std::uint64_t seed = 1;              // the Metropolis runs
  int rounds = 3;                      // matching rounds, each on what the one before left
  int sweeps = 500;                    // assignment steps per chain of A, per restart
  std::string source = "edits";        // what the user's groups, rules and paths came from, for errors
  std::string key_a = "key A", key_b = "key B";  // the keys' files, for errors
};

struct ChainMatch {
  std::size_t a = 0, b = 0;  // chain indices (= ids) in the round's graphs
  Configuration configuration;
  double cost = 0;
  bool user = false;         // a user's path made it
  std::size_t round = 0;     // 0: the keys' chains; k: what round k - 1 left (leftover chains)
};

class KortMatching {
 public:
  // Throws InputError naming options.source for a group naming an unknown chain, an unknown
  // rule, a path with fewer than 2 points, or a removed path that is not there; and for a key
  // of more than kMaxKortChains chains.
  KortMatching(const StrokeGraph& a, const StrokeGraph& b, const KortOptions& options = {});

  // The keys' own chain graphs (the first round's; chain ids as the edits name them).
  const ChainGraph& graph_a() const { return graphs_a_.front(); }
  const ChainGraph& graph_b() const { return graphs_b_.front(); }
  const ChainGraph& round_graph_a(std::size_t round) const { return graphs_a_[round]; }
  const ChainGraph& round_graph_b(std::size_t round) const { return graphs_b_[round]; }
  const std::vector<ChainMatch>& matches() const { return matches_; }
  ChainPair pair(const ChainMatch& m) const;
  // The first round's match of a chain of graph_a() (graph_b()), if any.
  std::optional<std::size_t> match_of_a(std::size_t chain) const;
  std::optional<std::size_t> match_of_b(std::size_t chain) const;
  // What has no partner after every round: unassigned chains and uncovered stretches.
  const std::vector<Chain>& unpartnered_a() const { return unpartnered_a_; }
  const std::vector<Chain>& unpartnered_b() const { return unpartnered_b_; }

  // Key B's stroke that most of stroke_a's length maps onto, if its chain is matched.
  std::optional<int> partner_of_stroke(int stroke_a) const;

  struct Report {
    std::size_t allowed = 0, forbidden = 0, optimised = 0;  // pairs of chains, over every round
    // The first round's assignment (the keys' own chains), both ways: totals (assignment_cost),
    // chains matched, and how many assignments the two agree on.
    double metropolis_cost = 0, hungarian_cost = 0;
    std::size_t metropolis_matched = 0, hungarian_matched = 0, agreeing = 0;
    int hungarian_incompatible = 0;  // pairs of its assignments that a two-assignment rule forbids
    std::size_t rounds = 1, later_rounds_matched = 0;  // matches found after the first round
    double residual_motion_px = 0;   // residual_motion at motion_quantile
    double translation_unit = 0;     // the translation scale used, of the canvas diagonal
  };
  const Report& report() const { return report_; }

 private:
  using UserPaths = std::map<std::pair<std::size_t, std::size_t>, std::vector<UserPath>>;
  const ChainGraph& ga() const { return graphs_a_[round_]; }  // the current round's
  const ChainGraph& gb() const { return graphs_b_[round_]; }
  ChainPair chain_pair(std::size_t a, std::size_t b, std::size_t round) const;
  void match_round(const KortOptions& o);
  std::vector<Chain> leftovers(bool key_a) const;
  void add_user_paths(const KortOptions& o);
  std::vector<double> initial_costs(const RuleSet& rules, const SearchOptions& search, const UserPaths& user,
                                    const KortOptions& o);
  std::vector<char> worth_optimising(const std::vector<double>& initial, const KortOptions& o) const;
  std::map<std::size_t, Configuration> optimise(const std::vector<char>& worth, const SearchOptions& search,
                                                const UserPaths& user, const KortOptions& o, std::vector<double>& cost);
  void remove_paths(const KortOptions& o);

  std::deque<ChainGraph> graphs_a_, graphs_b_;  // per round (a deque: references stay valid)
  std::size_t round_ = 0;
  std::vector<std::vector<cv::Matx22d>> motions_;  // per round: frame_motion by (frame of A + 1, frame of B + 1)
  std::vector<Chain> unpartnered_a_, unpartnered_b_;
  double scale_ = 1, min_scale_ = 1;
  std::vector<ChainMatch> matches_;
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, UserPath>> user_paths_;
  Report report_;
};

}  // namespace celkit::kort
