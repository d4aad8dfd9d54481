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
// interpolated exactly, up to the blend of neighbouring exact local fits. A tile grows its support
// until it holds samples of both ends of the z range, so the surface between two keys is fitted
// from both. `tile_size <= 0` makes one global tile: the dense direct solve, kept as the reference.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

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

  // Values at many points (x, y, z interleaved), in parallel.
  void evaluate(std::span<const float> xyz, std::span<float> values) const;

  std::size_t tile_count() const { return tiles_.size(); }
  // Sum over tiles of the samples each solved for (the work of the fit).
  std::size_t solved_samples() const;

 private:
  struct Tile {
    double cx = 0, cy = 0, radius = 0;  // support disc; weights vanish outside
    double zc = 0;                      // local coordinates: (x - cx, y - cy, z - zc) / scale
    double scale = 1;
    std::vector<std::array<double, 3>> centres;  // in local coordinates
    std::vector<double> weights;                 // kernel weights
    double a0 = 0, ax = 0, ay = 0, az = 0;       // the linear polynomial
  };

  double tile_value(const Tile& tile, double x, double y, double z) const;
  void fit_tile(Tile& tile, std::span<const RbfSample> samples, const std::vector<std::size_t>& ids);

  std::vector<Tile> tiles_;
  // Tiles whose support meets each cell of the lookup grid.
  double cell_ = 1, x0_ = 0, y0_ = 0;
  int cols_ = 1, rows_ = 1;
  std::vector<std::vector<int>> cell_tiles_;
};

}  // namespace celkit::contour
