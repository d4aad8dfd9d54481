#include <celkit/contour/rbf_interpolant.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <celkit/core/error.h>

namespace celkit::contour {
namespace {

constexpr int kMaxTileSamples = 700;  // stop growing a support past this many samples
constexpr double kRidge = 1e-6;

// Wendland's compactly supported C2 function on [0, 1], the partition-of-unity weight.
double wendland(double r) {
  if (r >= 1.0) return 0.0;
  const double s = 1.0 - r;
  return s * s * s * s * (4.0 * r + 1.0);
}

double cube_of_distance(double dx, double dy, double dz) {
  const double r2 = dx * dx + dy * dy + dz * dz;
  return r2 * std::sqrt(r2);
}

}  // namespace

// The samples' bounding box, and whether they span two ends of z (two keys) or one plane.
struct RbfInterpolant::Extent {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0, zmin = 0, zmax = 0;
  double z_tolerance = 0;
  bool two_ends = false;
};

RbfInterpolant::RbfInterpolant(std::span<const RbfSample> samples, const RbfOptions& options) {
  const Extent extent = extent_of(samples);
  if (options.tile_size <= 0) {
    fit_global(samples, extent);
    return;
  }
  cell_ = options.tile_size;
  x0_ = extent.xmin, y0_ = extent.ymin;
  cols_ = static_cast<int>(std::floor((extent.xmax - extent.xmin) / cell_)) + 1;
  rows_ = static_cast<int>(std::floor((extent.ymax - extent.ymin) / cell_)) + 1;
  const Bins bins = bin_samples(samples);
  fit_tiles(samples, bins, extent, options);
  index_supports();
}

RbfInterpolant::Extent RbfInterpolant::extent_of(std::span<const RbfSample> samples) {
  if (samples.size() < 5) throw InputError("RBF fit: needs at least 5 samples, got " + std::to_string(samples.size()));
  Extent e;
  e.xmin = e.xmax = samples[0].x, e.ymin = e.ymax = samples[0].y, e.zmin = e.zmax = samples[0].z;
  for (const auto& s : samples) {
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z) || !std::isfinite(s.value)) {
      throw InputError("RBF fit: a sample is not finite");
    }
    e.xmin = std::min(e.xmin, s.x), e.xmax = std::max(e.xmax, s.x);
    e.ymin = std::min(e.ymin, s.y), e.ymax = std::max(e.ymax, s.y);
    e.zmin = std::min(e.zmin, s.z), e.zmax = std::max(e.zmax, s.z);
  }
  e.z_tolerance = 1e-9 * (1.0 + e.zmax - e.zmin);
  e.two_ends = e.zmax - e.zmin > e.z_tolerance;
  return e;
}

// The dense direct solve: one tile, weight 1 everywhere.
void RbfInterpolant::fit_global(std::span<const RbfSample> samples, const Extent& e) {
  Tile tile;
  tile.cx = 0.5 * (e.xmin + e.xmax), tile.cy = 0.5 * (e.ymin + e.ymax);
  tile.radius = std::numeric_limits<double>::infinity();
  tile.scale = std::max({e.xmax - e.xmin, e.ymax - e.ymin, e.zmax - e.zmin, 1.0});
  std::vector<std::size_t> all(samples.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  fit_tile(tile, samples, all);
  tiles_.push_back(std::move(tile));
  cell_tiles_.assign(1, {0});
  cell_ = std::numeric_limits<double>::infinity();
}

// The samples of each cell of the tile grid.
RbfInterpolant::Bins RbfInterpolant::bin_samples(std::span<const RbfSample> samples) const {
  Bins bins(static_cast<std::size_t>(cols_) * rows_);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int c = std::min(cols_ - 1, static_cast<int>((samples[i].x - x0_) / cell_));
    const int r = std::min(rows_ - 1, static_cast<int>((samples[i].y - y0_) / cell_));
    bins[static_cast<std::size_t>(r) * cols_ + c].push_back(i);
  }
  return bins;
}

// One tile per occupied cell, fitted in parallel.
void RbfInterpolant::fit_tiles(std::span<const RbfSample> samples, const Bins& bins, const Extent& extent,
                               const RbfOptions& options) {
  std::vector<std::pair<int, int>> occupied;
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c)
      if (!bins[static_cast<std::size_t>(r) * cols_ + c].empty()) occupied.emplace_back(c, r);
  tiles_.resize(occupied.size());
  tbb::parallel_for(std::size_t{0}, occupied.size(), [&](std::size_t t) {
    const auto [c, r] = occupied[t];
    Tile& tile = tiles_[t];
    tile.cx = x0_ + (c + 0.5) * cell_, tile.cy = y0_ + (r + 0.5) * cell_;
    const std::vector<std::size_t> ids = grow_support(tile, c, r, samples, bins, extent, options);
    tile.scale = tile.radius;
    fit_tile(tile, samples, ids);
  });
}

// A tile's support starts at the cell's circumscribed disc (with some overlap) and grows until it
// sees enough of both keys. Sets tile.radius; returns the samples inside.
std::vector<std::size_t> RbfInterpolant::grow_support(Tile& tile, int c, int r, std::span<const RbfSample> samples,
                                                      const Bins& bins, const Extent& e, const RbfOptions& o) const {
  const double first_radius = cell_;  // reaches past the cell corners (at 0.71 cell)
  std::vector<std::size_t> ids;
  for (double radius = first_radius;; radius *= 1.5) {
    ids.clear();
    int low = 0, high = 0;
    const int reach = static_cast<int>(std::ceil(radius / cell_));
    for (int rr = std::max(0, r - reach); rr <= std::min(rows_ - 1, r + reach); ++rr) {
      for (int cc = std::max(0, c - reach); cc <= std::min(cols_ - 1, c + reach); ++cc) {
        for (std::size_t i : bins[static_cast<std::size_t>(rr) * cols_ + cc]) {
          const double dx = samples[i].x - tile.cx, dy = samples[i].y - tile.cy;
          if (dx * dx + dy * dy >= radius * radius) continue;
          ids.push_back(i);
          low += samples[i].z <= e.zmin + e.z_tolerance;
          high += samples[i].z >= e.zmax - e.z_tolerance;
        }
      }
    }
    tile.radius = radius;
    const bool enough = !e.two_ends || (low >= o.min_samples && high >= o.min_samples);
    if (enough || radius * 1.5 > o.max_growth * first_radius || ids.size() >= static_cast<std::size_t>(kMaxTileSamples))
      return ids;
  }
}

// For each cell, the tiles whose support reaches into it.
void RbfInterpolant::index_supports() {
  cell_tiles_.assign(static_cast<std::size_t>(cols_) * rows_, {});
  for (std::size_t t = 0; t < tiles_.size(); ++t) {
    const Tile& tile = tiles_[t];
    const int c0 = std::max(0, static_cast<int>(std::floor((tile.cx - tile.radius - x0_) / cell_)));
    const int c1 = std::min(cols_ - 1, static_cast<int>(std::floor((tile.cx + tile.radius - x0_) / cell_)));
    const int r0 = std::max(0, static_cast<int>(std::floor((tile.cy - tile.radius - y0_) / cell_)));
    const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor((tile.cy + tile.radius - y0_) / cell_)));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) cell_tiles_[static_cast<std::size_t>(r) * cols_ + c].push_back(static_cast<int>(t));
  }
}

void RbfInterpolant::fit_tile(Tile& tile, std::span<const RbfSample> samples, const std::vector<std::size_t>& ids) {
  const Eigen::Index n = static_cast<Eigen::Index>(ids.size());
  double zc = 0;
  for (std::size_t i : ids) zc += samples[i].z;
  zc /= static_cast<double>(std::max<Eigen::Index>(n, 1));
  Eigen::MatrixXd pts(n, 3);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 4);
  double zspread = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto& s = samples[ids[static_cast<std::size_t>(k)]];
    pts(k, 0) = (s.x - tile.cx) / tile.scale;
    pts(k, 1) = (s.y - tile.cy) / tile.scale;
    pts(k, 2) = (s.z - zc) / tile.scale;
    zspread = std::max(zspread, std::abs(pts(k, 2)));
    rhs(k) = s.value;
  }
  // A tile that sees one z plane only cannot determine the z slope: leave it out (zero).
  const Eigen::Index terms = zspread > 1e-9 ? 4 : 3;
  const Eigen::Index m = n + terms;
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(m, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < i; ++j) {
      const double v = cube_of_distance(pts(i, 0) - pts(j, 0), pts(i, 1) - pts(j, 1), pts(i, 2) - pts(j, 2));
      system(i, j) = v, system(j, i) = v;
    }
    system(i, n) = system(n, i) = 1.0;
    for (Eigen::Index d = 0; d + 1 < terms; ++d) system(i, n + 1 + d) = system(n + 1 + d, i) = pts(i, d);
  }
  const Eigen::VectorXd b = rhs.head(m);
  // A small ridge (Tikhonov; Carr et al.'s smoothing term in the limit) keeps the local systems
  // stable. In tile units (radius 1) neighbouring samples a pixel apart have kernel values near
  // 2e-4, far above it. Measured on the kid: no ridge gave the body back at IoU 0.9991 from
  // identical keys, any ridge from 1e-8 to 1e-5 at 0.99998, and the inbetweens 0.1 % better.
  system.topLeftCorner(n, n).diagonal().array() += kRidge;
  // Accept a solve by its backward error: r^3 weights on pixel-spaced samples are large and
  // cancel, so only a residual relative to |M| |x| says whether the factorisation did its job.
  const auto accurate = [&](const Eigen::VectorXd& x) {
    if (!x.allFinite()) return false;
    const double scale = system.cwiseAbs().maxCoeff() * x.cwiseAbs().sum() + b.cwiseAbs().maxCoeff();
    return (system * x - b).cwiseAbs().maxCoeff() <= 1e-10 * scale;
  };
  Eigen::VectorXd x = system.partialPivLu().solve(b);
  if (!accurate(x)) {
    x = system.fullPivLu().solve(b);
    if (!accurate(x)) {
      throw NumericError("RBF fit: the local system near (" + std::to_string(tile.cx) + ", " +
                         std::to_string(tile.cy) + ") is singular (duplicate or degenerate samples)");
    }
  }
  tile.zc = zc;
  tile.px.resize(static_cast<std::size_t>(n)), tile.py.resize(tile.px.size()), tile.pz.resize(tile.px.size());
  tile.weights.resize(tile.px.size());
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    tile.px[i] = pts(k, 0), tile.py[i] = pts(k, 1), tile.pz[i] = pts(k, 2), tile.weights[i] = x(k);
  }
  tile.a0 = x(n), tile.ax = x(n + 1), tile.ay = x(n + 2), tile.az = terms == 4 ? x(n + 3) : 0.0;
}

void RbfInterpolant::covering_tiles(double x, double y, std::vector<std::pair<int, double>>& out) const {
  out.clear();
  if (tiles_.size() == 1 && std::isinf(tiles_[0].radius)) {
    out.emplace_back(0, 1.0);
    return;
  }
  const int c = std::clamp(static_cast<int>(std::floor((x - x0_) / cell_)), 0, cols_ - 1);
  const int r = std::clamp(static_cast<int>(std::floor((y - y0_) / cell_)), 0, rows_ - 1);
  double total = 0;
  for (int t : cell_tiles_[static_cast<std::size_t>(r) * cols_ + c]) {
    const Tile& tile = tiles_[static_cast<std::size_t>(t)];
    const double w = wendland(std::hypot(x - tile.cx, y - tile.cy) / tile.radius);
    if (w <= 0) continue;
    out.emplace_back(t, w);
    total += w;
  }
  if (total > 0) {
    for (auto& [t, w] : out) w /= total;
    return;
  }
  // Outside every support (far from all samples): the nearest tile's own fit.
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < tiles_.size(); ++t) {
    const double d = std::hypot(x - tiles_[t].cx, y - tiles_[t].cy) / tiles_[t].radius;
    if (d < best) best = d, nearest = t;
  }
  out.emplace_back(static_cast<int>(nearest), 1.0);
}

double RbfInterpolant::operator()(double x, double y, double z) const {
  std::vector<std::pair<int, double>> tiles;
  covering_tiles(x, y, tiles);
  double sum = 0;
  for (const auto& [t, w] : tiles) add_tile_column(tiles_[static_cast<std::size_t>(t)], w, x, y, {&z, 1}, &sum);
  return sum;
}

void RbfInterpolant::add_tile_column(const Tile& tile, double weight, double x, double y, std::span<const double> zs,
                                     double* out) const {
  const double u = (x - tile.cx) / tile.scale, v = (y - tile.cy) / tile.scale;
  const std::size_t n = tile.weights.size(), levels = zs.size();
  const double *px = tile.px.data(), *py = tile.py.data(), *pz = tile.pz.data(), *wt = tile.weights.data();
  for (std::size_t j = 0; j < levels; ++j) {
    const double w = (zs[j] - tile.zc) / tile.scale;
    double sum = tile.a0 + tile.ax * u + tile.ay * v + tile.az * w;
#pragma omp simd reduction(+ : sum)
    for (std::size_t k = 0; k < n; ++k) {
      const double dx = u - px[k], dy = v - py[k], dz = w - pz[k];
      const double r2 = dx * dx + dy * dy + dz * dz;
      sum += wt[k] * r2 * std::sqrt(r2);
    }
    out[j] += weight * sum;
  }
}

void RbfInterpolant::evaluate_columns(std::span<const cv::Point2f> xy, std::span<const double> zs,
                                      std::span<float> values) const {
  if (zs.empty() || zs.size() > kMaxColumnLevels || values.size() != xy.size() * zs.size()) {
    throw InputError("RBF evaluate: wrong number of levels or values");
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, xy.size(), 64), [&](const auto& range) {
    std::vector<std::pair<int, double>> tiles;
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      double column[kMaxColumnLevels] = {};
      covering_tiles(xy[i].x, xy[i].y, tiles);
      for (const auto& [t, w] : tiles) add_tile_column(tiles_[static_cast<std::size_t>(t)], w, xy[i].x, xy[i].y, zs, column);
      for (std::size_t j = 0; j < zs.size(); ++j) values[i * zs.size() + j] = static_cast<float>(column[j]);
    }
  });
}

std::size_t RbfInterpolant::solved_samples() const {
  std::size_t n = 0;
  for (const auto& tile : tiles_) n += tile.weights.size();
  return n;
}

}  // namespace celkit::contour
