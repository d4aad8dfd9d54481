#pragma once
// Scattered-data interpolation in 3-D with radial basis functions (Turk & O'Brien; Carr et al.
// 2001, as used by de Juan & Bodenheimer Sec. 4.2): the polyharmonic kernel phi(r) = r^3 with a
// linear polynomial, s(p) = sum_i w_i phi(|p - c_i|) + a + b.p, interpolating every sample.
//
// A global solve costs O(n^3) in the number of samples, and contours of every pixel of two keys
// give thousands. So the space is split into square tiles in (x, y) (z, the key axis, stays
// whole): each tile solves its own dense system over the samples within its support radius, and
// the local fits are blended by a partition of unity with Wendland weights (Wendland 1995;
// Ohtake et al. 2003, "multi-level partition of unity implicits"). Every sample is still
// interpolated, up to a tiny ridge that keeps the local systems stable (see the .cpp) and the
// blend of neighbouring local fits. A tile grows its support
// until it holds samples of both ends of the z range, so the surface between two keys is fitted
// from both. `tile_size <= 0` makes one global tile: the dense direct solve, kept as the reference.
#include <cstddef>
#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

namespace celkit::contour {

struct RbfSample {
  double x = 0, y = 0, z = 0;
  double value = 0;
};

struct RbfOptions {
  double tile_size = 16.0;  // cell edge in x, y; <= 0 for one global solve
  int min_samples = 24;     // a tile's support grows until it holds this many of each z end
  double max_growth = 8.0;  // ... but to at most this many times its first radius
};

class RbfInterpolant {
 public:
  // Fits the interpolant. Throws InputError for fewer than 5 samples or a non-finite sample,
  // NumericError if a local system cannot be solved to a finite, accurate result.
  RbfInterpolant(std::span<const RbfSample> samples, const RbfOptions& options = {});

  double operator()(double x, double y, double z) const;

  // Values on columns: at every (x, y) of `xy` and every z of `zs` (at most kMaxColumnLevels),
  // values[i * zs.size() + k] = s(x_i, y_i, zs[k]); in parallel.
  static constexpr std::size_t kMaxColumnLevels = 8;
  void evaluate_columns(std::span<const cv::Point2f> xy, std::span<const double> zs, std::span<float> values) const;

  std::size_t tile_count() const { return tiles_.size(); }
  // Sum over tiles of the samples each solved for (the work of the fit).
  std::size_t solved_samples() const;

 private:
  struct Tile {
    double cx = 0, cy = 0, radius = 0;  // support disc; weights vanish outside
    double zc = 0;                      // local coordinates: (x - cx, y - cy, z - zc) / scale
    double scale = 1;
    // Centres in local coordinates and their kernel weights, as separate arrays so evaluation
    // vectorises. Double: on contours sampled every pixel the weights are large and cancel, and
    // rounding them to float moved the kid's inbetween silhouettes by 0.1-0.4 % IoU.
    std::vector<double> px, py, pz, weights;
    double a0 = 0, ax = 0, ay = 0, az = 0;       // the linear polynomial
  };

  // Adds weight * the tile's value at (x, y, zs[k]) to out[k].
  void add_tile_column(const Tile& tile, double weight, double x, double y, std::span<const double> zs, double* out) const;
  // The tiles covering (x, y) with their partition-of-unity weights (normalised), or the nearest
  // tile with weight 1 outside every support.
  void covering_tiles(double x, double y, std::vector<std::pair<int, double>>& out) const;
  // The fit's steps (the .cpp): the samples' extent, then one global tile, or the samples binned
  // into the tile grid, each tile's support grown and its local system solved, and the supports
  // indexed by cell.
  struct Extent;
  using Bins = std::vector<std::vector<std::size_t>>;
  static Extent extent_of(std::span<const RbfSample> samples);
  void fit_global(std::span<const RbfSample> samples, const Extent& extent);
  Bins bin_samples(std::span<const RbfSample> samples) const;
  void fit_tiles(std::span<const RbfSample> samples, const Bins& bins, const Extent& extent, const RbfOptions& options);
  std::vector<std::size_t> grow_support(Tile& tile, int c, int r, std::span<const RbfSample> samples, const Bins& bins,
                                        const Extent& extent, const RbfOptions& options) const;
  void index_supports();
  void fit_tile(Tile& tile, std::span<const RbfSample> samples, const std::vector<std::size_t>& ids);

  std::vector<Tile> tiles_;
  // Tiles whose support meets each cell of the lookup grid.
  double cell_ = 1, x0_ = 0, y0_ = 0;
  int cols_ = 1, rows_ = 1;
  std::vector<std::vector<int>> cell_tiles_;
};

}  // namespace celkit::contour
