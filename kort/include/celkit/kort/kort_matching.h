#pragma once
// Kort's matcher (Sec. 5.7, steps 1-4): both keys grouped into stroke chain graphs (Sec. 5.1-5.2),
// the assignments the rules forbid found (Sec. 5.3), the best animation paths of every pair
// worth trying (Sec. 5.4), and the lowest-cost allowed set of assignments (Sec. 5.5). Chains
// without a partner stay unassigned. The user's paths (Sec. 4) force their assignment and stay
// in its configuration; removed paths are taken out afterwards.
#include <cstdint>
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
  double translation_scale = 0.05;     // the length translation is measured in, of the canvas diagonal,
  double min_translation_scale_px = 8; // ... or a pair's mean chain length, if shorter, but not below this
  std::uint64_t seed = 1;              // the Metropolis runs
  int sweeps = 500;                    // assignment steps per chain of A, per restart
  std::string source = "edits";        // what the user's groups, rules and paths came from, for errors
};

struct ChainMatch {
  std::size_t a = 0, b = 0;  // chain indices (= ids)
  Configuration configuration;
  double cost = 0;
  bool user = false;         // a user's path made it
};

class KortMatching {
 public:
  // Throws InputError naming options.source for a group naming an unknown chain, an unknown
  // rule, a path with fewer than 2 points, or a removed path that is not there.
  KortMatching(const StrokeGraph& a, const StrokeGraph& b, const KortOptions& options = {});

  const ChainGraph& graph_a() const { return graph_a_; }
  const ChainGraph& graph_b() const { return graph_b_; }
  const std::vector<ChainMatch>& matches() const { return matches_; }
  ChainPair pair(const ChainMatch& m) const;
  std::optional<std::size_t> match_of_a(std::size_t chain) const;
  std::optional<std::size_t> match_of_b(std::size_t chain) const;

  // Key B's stroke that most of stroke_a's length maps onto, if its chain is matched.
  std::optional<int> partner_of_stroke(int stroke_a) const;

  struct Report {
    std::size_t allowed = 0, forbidden = 0, optimised = 0;  // pairs of chains
    double metropolis_cost = 0, hungarian_cost = 0;          // totals (assignment_cost)
    std::size_t metropolis_matched = 0, hungarian_matched = 0, agreeing = 0;
    int hungarian_incompatible = 0;  // pairs of its assignments that a two-assignment rule forbids
  };
  const Report& report() const { return report_; }

 private:
  using UserPaths = std::map<std::pair<std::size_t, std::size_t>, std::vector<UserPath>>;
  ChainPair chain_pair(std::size_t a, std::size_t b) const;
  void add_user_paths(const KortOptions& o);
  std::vector<double> initial_costs(const RuleSet& rules, const SearchOptions& search, const UserPaths& user,
                                    const KortOptions& o);
  std::vector<char> worth_optimising(const std::vector<double>& initial, const KortOptions& o) const;
  std::map<std::size_t, Configuration> optimise(const std::vector<char>& worth, const SearchOptions& search,
                                                const UserPaths& user, const KortOptions& o, std::vector<double>& cost);
  void remove_paths(const KortOptions& o);

  ChainGraph graph_a_, graph_b_;
  double scale_ = 1, min_scale_ = 1;
  std::vector<ChainMatch> matches_;
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, UserPath>> user_paths_;
  Report report_;
};

}  // namespace celkit::kort
