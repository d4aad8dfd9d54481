#include <celkit/kort/assignment.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace celkit::kort {
namespace {

constexpr double kHungarianForbidden = 1e9;  // a finite stand-in, so the potentials stay finite
constexpr double kHungarianFixed = -1e6;     // a user's assignment, always taken

// The annealing's state and its steps.
class Annealing {
 public:
  Annealing(const AssignmentProblem& p, const MetropolisOptions& o) : p_(p), random_(o.seed) {
    match_a_.assign(p.m, -1), match_b_.assign(p.n, -1), locked_a_.assign(p.m, 0), locked_b_.assign(p.n, 0);
    partners_.resize(p.m);
    for (std::size_t a = 0; a < p.m; ++a)
      for (std::size_t x = 0; x < p.n; ++x)
        if (std::isfinite(p.at(a, x))) partners_[a].push_back(x);
    for (const auto& [a, x] : p.fixed) {
      match_a_[a] = static_cast<int>(x), match_b_[x] = static_cast<int>(a), locked_a_[a] = locked_b_[x] = 1;
    }
  }

  Assignment run(int sweeps) {
    const long steps = static_cast<long>(sweeps) * static_cast<long>(p_.m);
    std::uniform_real_distribution<double> unit(0, 1);
    for (long k = 0; k < steps && p_.m > 0; ++k) {
      const double temperature = p_.unassigned * std::pow(1e-3, static_cast<double>(k) / steps);
      const std::size_t a = std::min(p_.m - 1, static_cast<std::size_t>(unit(random_) * p_.m));
      const std::size_t options = partners_[a].size() + 1;
      const std::size_t r = std::min(options - 1, static_cast<std::size_t>(unit(random_) * options));
      const int x = r < partners_[a].size() ? static_cast<int>(partners_[a][r]) : -1;
      const bool swap = unit(random_) < 0.5;
      const double delta = step(a, x, swap, false);
      if (delta < 0 || unit(random_) < std::exp(-delta / temperature)) step(a, x, swap, true);
    }
    for (int pass = 0, changed = 1; changed && pass < 50; ++pass) {  // greedy to the nearest minimum
      changed = 0;
      for (std::size_t a = 0; a < p_.m; ++a) {
        for (std::size_t r = 0; r <= partners_[a].size(); ++r) {
          const int x = r < partners_[a].size() ? static_cast<int>(partners_[a][r]) : -1;
          for (bool swap : {false, true}) {
            if (step(a, x, swap, false) < -1e-12) step(a, x, swap, true), changed = 1;
          }
        }
      }
    }
    return match_a_;
  }

 private:
  double own(std::size_t a) const { return match_a_[a] < 0 ? p_.unassigned : p_.at(a, static_cast<std::size_t>(match_a_[a])); }

  bool fits(std::size_t a, std::size_t x, std::size_t skip1, std::size_t skip2) const {
    if (!p_.compatible) return true;
    const auto check = [&](std::size_t b) {
      if (b == a || b == skip1 || b == skip2 || match_a_[b] < 0) return true;
      return p_.compatible(a, x, b, static_cast<std::size_t>(match_a_[b]));
    };
    if (p_.related.empty()) {
      for (std::size_t b = 0; b < p_.m; ++b)
        if (!check(b)) return false;
      return true;
    }
    return std::all_of(p_.related[a].begin(), p_.related[a].end(), check);
  }

  // a -> x (x = -1: a unassigned), x taken from its holder; with `swap` the holder takes a's old
  // partner instead. Returns the change of the total, or +inf if the step is not allowed; with
  // `apply` makes it.
  double step(std::size_t a, int x, bool swap, bool apply) {
    const int x0 = match_a_[a];
    if (x == x0 || locked_a_[a] || (x >= 0 && locked_b_[static_cast<std::size_t>(x)])) return kForbidden;
    const std::size_t none = p_.m;
    if (x < 0) {
      if (apply) match_b_[static_cast<std::size_t>(x0)] = -1, match_a_[a] = -1;
      return 2 * p_.unassigned - own(a);
    }
    const std::size_t ux = static_cast<std::size_t>(x);
    const int holder = match_b_[ux];
    swap = swap && holder >= 0 && x0 >= 0 && std::isfinite(p_.at(static_cast<std::size_t>(holder), static_cast<std::size_t>(x0)));
    const std::size_t h = holder >= 0 ? static_cast<std::size_t>(holder) : none;
    if (!fits(a, ux, h, none)) return kForbidden;
    double delta = p_.at(a, ux) - own(a);
    if (holder >= 0) {
      if (swap) {
        const std::size_t ux0 = static_cast<std::size_t>(x0);
        if (!fits(h, ux0, a, none) || (p_.compatible && !p_.compatible(a, ux, h, ux0))) return kForbidden;
        delta += p_.at(h, ux0) - own(h);
      } else {
        delta += p_.unassigned - own(h);
      }
    } else {
      delta -= p_.unassigned;  // x was surplus
    }
    if (x0 >= 0 && !swap) delta += p_.unassigned;  // a's old partner becomes surplus
    if (apply) {
      if (x0 >= 0) match_b_[static_cast<std::size_t>(x0)] = -1;
      if (holder >= 0) match_a_[h] = -1;
      match_a_[a] = x, match_b_[ux] = static_cast<int>(a);
      if (swap) match_a_[h] = x0, match_b_[static_cast<std::size_t>(x0)] = holder;
    }
    return delta;
  }

  const AssignmentProblem& p_;
  std::mt19937_64 random_;
  std::vector<std::vector<std::size_t>> partners_;
  Assignment match_a_, match_b_;
  std::vector<char> locked_a_, locked_b_;
};

}  // namespace

double assignment_cost(const AssignmentProblem& p, const Assignment& match) {
  double total = 0;
  std::vector<char> taken(p.n, 0);
  for (std::size_t a = 0; a < p.m; ++a) {
    if (match[a] < 0) {
      total += p.unassigned;
      continue;
    }
    total += p.at(a, static_cast<std::size_t>(match[a]));
    taken[static_cast<std::size_t>(match[a])] = 1;
  }
  return total + p.unassigned * static_cast<double>(std::count(taken.begin(), taken.end(), 0));
}

int incompatible_pairs(const AssignmentProblem& p, const Assignment& match) {
  if (!p.compatible) return 0;
  int count = 0;
  for (std::size_t a = 0; a < p.m; ++a)
    for (std::size_t b = a + 1; b < p.m; ++b)
      if (match[a] >= 0 && match[b] >= 0 &&
          !p.compatible(a, static_cast<std::size_t>(match[a]), b, static_cast<std::size_t>(match[b]))) ++count;
  return count;
}

Assignment metropolis_assignment(const AssignmentProblem& p, const MetropolisOptions& o) {
  Assignment best;
  double best_cost = kForbidden;
  for (int run = 0; run < std::max(1, o.restarts); ++run) {
    MetropolisOptions r = o;
    r.seed = o.seed + static_cast<std::uint64_t>(run) * 0x9E3779B97F4A7C15ull;
    Assignment a = Annealing(p, r).run(o.sweeps);
    const double c = assignment_cost(p, a);
    if (best.empty() || c < best_cost) best = std::move(a), best_cost = c;
  }
  return best;
}

Assignment hungarian_assignment(const AssignmentProblem& p) {
  const std::size_t m = p.m, n = p.n, size = m + n;
  // Rows: A's chains, then one per chain of B (its surplus); columns: B's chains, then one per
  // chain of A (its unassignment). 1-based, as the potentials method is usually written.
  const auto cost = [&](std::size_t row, std::size_t col) {
    if (row < m && col < n) {
      for (const auto& [a, x] : p.fixed)
        if (a == row && x == col) return kHungarianFixed;
      return std::isfinite(p.at(row, col)) ? p.at(row, col) : kHungarianForbidden;
    }
    if (row < m) return col - n == row ? p.unassigned : kHungarianForbidden;
    if (col < n) return row - m == col ? p.unassigned : kHungarianForbidden;
    return 0.0;
  };
  std::vector<double> u(size + 1, 0), v(size + 1, 0);
  std::vector<std::size_t> row_of(size + 1, 0), way(size + 1, 0);
  for (std::size_t i = 1; i <= size; ++i) {
    row_of[0] = i;
    std::size_t j0 = 0;
    std::vector<double> least(size + 1, std::numeric_limits<double>::infinity());
    std::vector<char> used(size + 1, 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = row_of[j0];
      double delta = std::numeric_limits<double>::infinity();
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= size; ++j) {
        if (used[j]) continue;
        const double reduced = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (reduced < least[j]) least[j] = reduced, way[j] = j0;
        if (least[j] < delta) delta = least[j], j1 = j;
      }
      for (std::size_t j = 0; j <= size; ++j) {
        if (used[j]) u[row_of[j]] += delta, v[j] -= delta;
        else least[j] -= delta;
      }
      j0 = j1;
    } while (row_of[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      row_of[j0] = row_of[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  Assignment match(m, -1);
  for (std::size_t j = 1; j <= n; ++j) {
    const std::size_t row = row_of[j] - 1;
    if (row < m && std::isfinite(p.at(row, j - 1))) match[row] = static_cast<int>(j - 1);
  }
  return match;
}

}  // namespace celkit::kort
