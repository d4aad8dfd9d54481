#pragma once
// The lowest-cost set of assignments between the chains of two keys (Kort Sec. 5.5): every chain
// of A goes to one chain of B or stays unassigned (a -> 0), every chain of B is assigned or
// surplus (0 -> x); no chain twice, no forbidden assignment, and no two assignments that a rule
// forbids together. Leaving a chain out costs `unassigned`, so a chain is matched only where
// that is cheaper. The paper builds a pruned assignment tree; celkit searches the same space by
// the Metropolis algorithm (seeded, so reproducible), and solves in the same run the problem
// without the two-assignment rules exactly, by the Hungarian algorithm, to compare.
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace celkit::kort {

inline constexpr double kForbidden = std::numeric_limits<double>::infinity();

struct AssignmentProblem {
  std::size_t m = 0, n = 0;     // chains of A, of B
  std::vector<double> cost;     // m x n, row a; kForbidden where a -> x is not allowed
  double unassigned = 1;        // per chain left out, of either key
  // May a -> x and b -> y both be assigned? (the two-assignment rules; null: always)
  std::function<bool(std::size_t a, std::size_t x, std::size_t b, std::size_t y)> compatible;
  // Per chain of A, the chains of A whose assignments its own may break a rule with (the
  // others never do); empty: every chain.
  std::vector<std::vector<std::size_t>> related;
  std::vector<std::pair<std::size_t, std::size_t>> fixed;  // assignments the user made

  double at(std::size_t a, std::size_t x) const { return cost[a * n + x]; }
};

// Per chain of A its chain of B, or -1.
using Assignment = std::vector<int>;

// The total: the costs of the assignments plus `unassigned` per chain left out.
double assignment_cost(const AssignmentProblem& p, const Assignment& match);
// How many pairs of assignments break the two-assignment rules.
int incompatible_pairs(const AssignmentProblem& p, const Assignment& match);

struct MetropolisOptions {
  std::uint64_t seed = 1;
  int sweeps = 500;   // steps per chain of A
  int restarts = 2;   // independent runs (seeds derived from `seed`), the lowest total kept
};

// Simulated annealing over assignments from none: a step assigns a chain of A to another of its
// allowed partners (taking it from whoever had it), swaps two partners, or unassigns; a step
// that breaks a rule is never taken. Ends with greedy steps until none improves. The best of
// `restarts` runs.
Assignment metropolis_assignment(const AssignmentProblem& p, const MetropolisOptions& options = {});

// The exact minimum over the one-assignment rules (the two-assignment rules are ignored), by the
// Hungarian algorithm on the (m + n) x (m + n) matrix that adds a column per unassigned chain
// of A and a row per surplus chain of B.
Assignment hungarian_assignment(const AssignmentProblem& p);

}  // namespace celkit::kort
