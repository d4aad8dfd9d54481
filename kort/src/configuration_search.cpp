#include <celkit/kort/configuration_search.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <opencv2/core.hpp>

namespace celkit::kort {
namespace {

constexpr int kExtremumSamples = 48;
constexpr double kMinExtremumDegrees = 25;  // a turn this sharp over a few samples is an extremum
constexpr double kMinGap = 0.03;            // paths at least this far apart in alpha and beta
constexpr double kEndSnap = 0.01;           // a user path this near an open chain's end is its end path

// The chain parameters of the chain's sharpest turns.
std::vector<double> curvature_extrema(const Chain& c, int keep) {
  std::vector<cv::Point2d> p(kExtremumSamples);
  for (int j = 0; j < kExtremumSamples; ++j) p[j] = c.at(static_cast<double>(j) / (kExtremumSamples - (c.closed ? 0 : 1)));
  std::vector<std::pair<double, double>> turns;  // |turn|, parameter
  const int w = 2;
  for (int j = 0; j < kExtremumSamples; ++j) {
    if (!c.closed && (j < w || j + w >= kExtremumSamples)) continue;
    const auto idx = [&](int k) { return (k + kExtremumSamples) % kExtremumSamples; };
    const cv::Point2d d1 = p[idx(j)] - p[idx(j - w)], d2 = p[idx(j + w)] - p[idx(j)];
    turns.push_back({std::abs(std::atan2(d1.cross(d2), d1.dot(d2))), static_cast<double>(j)});
  }
  std::vector<double> found;
  std::vector<std::pair<double, double>> peaks;
  for (std::size_t k = 0; k < turns.size(); ++k) {
    const double prev = k > 0 ? turns[k - 1].first : (c.closed ? turns.back().first : 0);
    const double next = k + 1 < turns.size() ? turns[k + 1].first : (c.closed ? turns.front().first : 0);
    if (turns[k].first > kMinExtremumDegrees * std::numbers::pi / 180 && turns[k].first >= prev && turns[k].first > next) peaks.push_back(turns[k]);
  }
  std::sort(peaks.rbegin(), peaks.rend());
  for (std::size_t k = 0; k < peaks.size() && static_cast<int>(k) < keep; ++k)
    found.push_back(peaks[k].second / (kExtremumSamples - (c.closed ? 0 : 1)));
  return found;
}

// Inserts (alpha, beta) keeping both increasing and kMinGap apart; a fixed path displaces what
// is in its way, a free one gives way. False if a fixed path cannot be placed.
bool insert_path(const ChainPair& pair, Configuration& x, AnimationPath p) {
  auto& paths = x.paths;
  if (p.fixed && (p.alpha < kEndSnap || p.alpha > 1 - kEndSnap)) {
    AnimationPath& end = p.alpha < kEndSnap ? paths.front() : paths.back();
    if (std::abs(end.beta - p.beta) > 0.05 && std::abs(std::abs(end.beta - p.beta) - 1) > 0.05) return false;
    end.control = p.control, end.fixed = true;
    return true;
  }
  if (!p.fixed) p.control = 0.5 * (pair.point_a(x, p.alpha) + pair.point_b(x, p.beta));
  const auto conflicts = [&](const AnimationPath& q) {
    return std::abs(q.alpha - p.alpha) < kMinGap || std::abs(q.beta - p.beta) < kMinGap ||
           (q.alpha < p.alpha) != (q.beta < p.beta);
  };
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (!conflicts(paths[i])) continue;
    if (!p.fixed || paths[i].fixed || i == 0 || i + 1 == paths.size()) {
      if (p.fixed) return false;
      return true;  // a free path that does not fit is left out
    }
  }
  if (p.fixed) paths.erase(std::remove_if(paths.begin() + 1, paths.end() - 1, [&](const AnimationPath& q) { return conflicts(q); }), paths.end() - 1);
  paths.insert(std::upper_bound(paths.begin(), paths.end(), p, [](const AnimationPath& l, const AnimationPath& r) { return l.alpha < r.alpha; }), p);
  return true;
}

// Where on `on` the point nearest to p lies, as a chain parameter, and how far it is.
double nearest_parameter(const Chain& on, cv::Point2d p, double* distance = nullptr) {
  double s = 0;
  const double d = distance_to_chain(on, p, &s);
  if (distance) *distance = d;
  return s;
}

// For two open chains: the end paths moved to where each end of one chain is nearest the other
// chain (whichever end is nearer), so that the configuration covers only what both have.
void snap_ends(const ChainPair& pair, Configuration& x) {
  for (int side : {0, 1}) {
    AnimationPath& end = side ? x.paths.back() : x.paths.front();
    double da = 0, db = 0;
    const double on_b = pair.oriented_b(x, nearest_parameter(pair.b(), pair.carry(pair.point_a(x, side)), &da));
    const double on_a = pair.oriented_a(x, nearest_parameter(pair.a(), pair.carry_back(pair.point_b(x, side)), &db));
    if (da <= db) end.alpha = side, end.beta = on_b;
    else end.alpha = on_a, end.beta = side;
  }
  const auto& f = x.paths.front(), &l = x.paths.back();
  if (!(f.alpha < l.alpha && f.beta < l.beta)) x.paths.front() = {0, 0, {}, false}, x.paths.back() = {1, 1, {}, false};
}

Configuration start_configuration(const ChainPair& pair, bool reversed, double offset_a, double offset_b, bool snapped,
                                  const std::vector<double>& extrema_a, const std::vector<double>& extrema_b) {
  Configuration x;
  x.reversed = reversed, x.offset_a = offset_a, x.offset_b = offset_b;
  x.paths = {{0, 0, {}, false}, {1, 1, {}, false}};
  if (snapped) snap_ends(pair, x);
  for (AnimationPath& p : x.paths) p.control = 0.5 * (pair.point_a(x, p.alpha) + pair.point_b(x, p.beta));
  // Each extremum's partner on the other chain: the same parameter, or (snapped) the nearest
  // point once the chains' references are brought together.
  for (double s : extrema_a) {
    const double alpha = pair.oriented_a(x, s);
    const double beta = snapped ? pair.oriented_b(x, nearest_parameter(pair.b(), pair.carry(pair.a().at(s)))) : alpha;
    insert_path(pair, x, {alpha, beta, {}, false});
  }
  for (double s : extrema_b) {
    const double beta = pair.oriented_b(x, s);
    const double alpha = snapped ? pair.oriented_a(x, nearest_parameter(pair.a(), pair.carry_back(pair.b().at(s)))) : beta;
    insert_path(pair, x, {alpha, beta, {}, false});
  }
  return x;
}

// An end path of two open chains as one number: e >= 0 puts it at alpha = e (beta at the end),
// e < 0 at beta = -e (alpha at the end); measured from the chain's start or, for the last path,
// its end.
double end_parameter(const AnimationPath& p, bool last) {
  const double a = last ? 1 - p.alpha : p.alpha, b = last ? 1 - p.beta : p.beta;
  return a > 0 ? a : -b;
}

void set_end_parameter(AnimationPath& p, bool last, double e) {
  const double a = std::max(e, 0.0), b = std::max(-e, 0.0);
  p.alpha = last ? 1 - a : a, p.beta = last ? 1 - b : b;
}

}  // namespace

std::vector<Configuration> initial_configurations(const ChainPair& pair, const SearchOptions& o,
                                                  const std::vector<UserPath>& user) {
  const Chain &a = pair.a(), &b = pair.b();
  std::vector<double> offsets_a{0}, offsets_b{0};
  if (a.closed) {
    offsets_a.clear();
    for (int k = 0; k < o.offsets; ++k) offsets_a.push_back(static_cast<double>(k) / o.offsets);
    offsets_a.push_back(nearest_parameter(a, b.at(0)));
    for (const UserPath& u : user) offsets_a.push_back(u.s_a);
  } else if (b.closed) {
    offsets_b.clear();
    for (int k = 0; k < o.offsets; ++k) offsets_b.push_back(static_cast<double>(k) / o.offsets);
    offsets_b.push_back(nearest_parameter(b, a.at(0)));
    for (const UserPath& u : user) offsets_b.push_back(u.s_b);
  }
  const std::vector<double> extrema_a = o.max_extrema > 0 ? curvature_extrema(a, o.max_extrema) : std::vector<double>{};
  const std::vector<double> extrema_b = o.max_extrema > 0 ? curvature_extrema(b, o.max_extrema) : std::vector<double>{};
  std::vector<Configuration> out;
  for (bool reversed : {false, true}) {
    for (double oa : offsets_a) {
      for (double ob : offsets_b) {
        for (bool snapped : {false, true}) {
          if (snapped && (a.closed || b.closed)) continue;
          Configuration x = start_configuration(pair, reversed, oa, ob, snapped, extrema_a, extrema_b);
          if (a.closed && b.closed && !user.empty()) x.offset_b = user.front().s_b;
          bool fits = true;
          for (const UserPath& u : user)
            fits = fits && insert_path(pair, x, {pair.oriented_a(x, u.s_a), pair.oriented_b(x, u.s_b), u.control, true});
          if (fits) out.push_back(std::move(x));
        }
      }
    }
  }
  return out;
}

Fit best_initial(const ChainPair& pair, const SearchOptions& o) {
  SearchOptions ends_only = o;
  ends_only.max_extrema = 0;
  Fit best{{}, std::numeric_limits<double>::infinity()};
  for (Configuration& x : initial_configurations(pair, ends_only)) {
    const double c = pair.cost(x, o.weights);
    if (c < best.cost) best = {std::move(x), c};
  }
  return best;
}

Fit optimise_configuration(const ChainPair& pair, const Configuration& start, const SearchOptions& o,
                           std::mt19937_64& random) {
  Configuration x = start;
  double cost = pair.cost(x, o.weights);
  Fit best{x, cost};
  const double t0 = std::max(1e-4, 0.2 * cost);
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<double> normal(0, 1);
  const std::size_t n = x.paths.size();
  const bool offset = pair.a().closed || pair.b().closed;
  const std::size_t choices = 3 * n + (offset ? 1 : 0);
  for (int step = 0; step < o.iterations; ++step) {
    const double temperature = t0 * std::pow(1e-3, static_cast<double>(step) / o.iterations);
    Configuration y = x;
    const std::size_t pick = std::min(choices - 1, static_cast<std::size_t>(unit(random) * choices));
    if (pick == 3 * n) {
      (pair.a().closed ? y.offset_a : y.offset_b) += 0.02 * normal(random);
    } else {
      const std::size_t i = pick / 3;
      AnimationPath& p = y.paths[i];
      if (p.fixed) continue;
      const int what = static_cast<int>(pick % 3);
      if (what == 2) {
        const double reach = 0.1 * cv::norm(pair.point_b(y, p.beta) - pair.point_a(y, p.alpha)) + 1.0;
        // Two declarations, so the draws come in one order on every compiler (the order in which a
        // call's arguments are evaluated is not specified).
        const double dy = normal(random), dx = normal(random);
        p.control += reach * cv::Point2d(dx, dy);
      } else if (i == 0 || i + 1 == n) {
        if (what == 1 || pair.a().closed || pair.b().closed) continue;  // closed chains are covered whole
        const bool last = i + 1 == n;
        set_end_parameter(p, last, end_parameter(p, last) + 0.05 * normal(random));
        const AnimationPath& next = y.paths[last ? i - 1 : i + 1];
        if (last ? !(p.alpha > next.alpha + 1e-4 && p.beta > next.beta + 1e-4)
                 : !(p.alpha < next.alpha - 1e-4 && p.beta < next.beta - 1e-4)) continue;
        if (std::abs(end_parameter(p, last)) > 0.9) continue;
      } else {
        double& v = what == 0 ? p.alpha : p.beta;
        const double lo = what == 0 ? y.paths[i - 1].alpha : y.paths[i - 1].beta;
        const double hi = what == 0 ? y.paths[i + 1].alpha : y.paths[i + 1].beta;
        v += 0.3 * std::min(v - lo, hi - v) * normal(random);
        if (!(v > lo + 1e-4 && v < hi - 1e-4)) continue;
      }
    }
    const double c = pair.cost(y, o.weights);
    if (c < cost || unit(random) < std::exp((cost - c) / temperature)) {
      x = std::move(y), cost = c;
      if (cost < best.cost) best = {x, cost};
    }
  }
  return best;
}

Fit best_configuration(const ChainPair& pair, const SearchOptions& o, std::mt19937_64& random,
                       const std::vector<UserPath>& user) {
  std::vector<Fit> starts;
  for (Configuration& x : initial_configurations(pair, o, user)) starts.push_back({std::move(x), 0.0});
  if (starts.empty()) return {{}, std::numeric_limits<double>::infinity()};
  for (Fit& f : starts) f.cost = pair.cost(f.configuration, o.weights);
  std::sort(starts.begin(), starts.end(), [](const Fit& l, const Fit& r) { return l.cost < r.cost; });
  Fit best{{}, std::numeric_limits<double>::infinity()};
  for (std::size_t k = 0; k < starts.size() && static_cast<int>(k) < o.refined; ++k) {
    Fit f = optimise_configuration(pair, starts[k].configuration, o, random);
    if (f.cost < best.cost) best = std::move(f);
  }
  remove_redundant_paths(pair, best.configuration);
  best.cost = pair.cost(best.configuration, o.weights);
  return best;
}

void remove_redundant_paths(const ChainPair& pair, Configuration& x) {
  for (std::size_t i = 1; i + 1 < x.paths.size();) {
    const AnimationPath &l = x.paths[i - 1], &p = x.paths[i], &r = x.paths[i + 1];
    const double f = (p.alpha - l.alpha) / (r.alpha - l.alpha);
    const double beta = l.beta + f * (r.beta - l.beta);
    const cv::Point2d off_l = l.control - 0.5 * (pair.point_a(x, l.alpha) + pair.point_b(x, l.beta));
    const cv::Point2d off_r = r.control - 0.5 * (pair.point_a(x, r.alpha) + pair.point_b(x, r.beta));
    const cv::Point2d off_p = p.control - 0.5 * (pair.point_a(x, p.alpha) + pair.point_b(x, p.beta));
    const bool combination = std::abs(beta - p.beta) < 0.01 && cv::norm(off_p - (off_l + f * (off_r - off_l))) < 0.5;
    if (combination && !p.fixed) x.paths.erase(x.paths.begin() + static_cast<long>(i));
    else ++i;
  }
}

}  // namespace celkit::kort
