#pragma once
// Finding the best animation paths between two chains (Kort Sec. 5.4.3-5.4.4): initial
// configurations at the chains' curvature extrema, for both directions of chain B and, for
// closed chains, several start offsets; the most promising improved by the Metropolis
// algorithm (every alpha, beta, control point and offset may change); the lowest-cost one kept,
// and the paths that are combinations of their neighbours removed as redundant.
#include <random>
#include <vector>

#include <celkit/kort/configuration.h>

namespace celkit::kort {

struct SearchOptions {
  int offsets = 4;         // start offsets tried for a closed chain (plus the nearest-point one)
  int refined = 1;         // the lowest-cost initial configurations optimised
  int iterations = 100;    // Metropolis steps per optimised configuration
  int max_extrema = 4;     // curvature extrema per chain that become paths
  CostWeights weights;
};

// A path the user drew (Kort Sec. 4): from chain A's point s_a to chain B's point s_b (the
// chains' own parameters), bending through `control`.
struct UserPath {
  double s_a = 0, s_b = 0;
  cv::Point2d control;
};

struct Fit {
  Configuration configuration;
  double cost = 0;
};

// Sec. 5.4.3: every initial configuration, each with the user's paths in it (a configuration
// they do not fit monotonically is left out).
std::vector<Configuration> initial_configurations(const ChainPair& pair, const SearchOptions& options,
                                                  const std::vector<UserPath>& user = {});

// The lowest cost of the initial configurations with paths at the ends only (no extrema), a
// quick screen of which pairs are worth optimising.
Fit best_initial(const ChainPair& pair, const SearchOptions& options);

// Sec. 5.4.4: the Metropolis algorithm from `start` (seeded by `random`), the best state kept.
Fit optimise_configuration(const ChainPair& pair, const Configuration& start, const SearchOptions& options,
                           std::mt19937_64& random);

// The whole search; the paths that are combinations of their neighbours removed at the end.
Fit best_configuration(const ChainPair& pair, const SearchOptions& options, std::mt19937_64& random,
                       const std::vector<UserPath>& user = {});

// Removes every interior path whose alpha, beta and control point are the interpolation of its
// neighbours' (within 1/100 of the parameter and 1/2 px).
void remove_redundant_paths(const ChainPair& pair, Configuration& x);

}  // namespace celkit::kort
