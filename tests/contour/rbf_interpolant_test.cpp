#include <celkit/contour/rbf_interpolant.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <celkit/core/error.h>

namespace celkit::contour {
namespace {

std::vector<RbfSample> samples_of(double (*f)(double, double, double), int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(0, 100), z(0, 2);
  std::vector<RbfSample> samples;
  for (int i = 0; i < n; ++i) {
    const double x = xy(rng), y = xy(rng), zz = i % 2 ? 2.0 : z(rng) < 1 ? 0.0 : 2.0;
    samples.push_back({x, y, zz, f(x, y, zz)});
  }
  return samples;
}

double linear(double x, double y, double z) { return 0.3 * x - 0.7 * y + 2.0 * z + 5.0; }
double wave(double x, double y, double z) { return std::sin(0.05 * x) * std::cos(0.04 * y) + 0.1 * z; }

TEST(RbfInterpolant, InterpolatesEverySampleTiledAndDense) {
  const auto samples = samples_of(wave, 1500, 1);
  for (double tile : {16.0, 0.0}) {
    RbfOptions options;
    options.tile_size = tile;
    const RbfInterpolant s(samples, options);
    double worst = 0;
    for (const auto& p : samples) worst = std::max(worst, std::abs(s(p.x, p.y, p.z) - p.value));
    EXPECT_LT(worst, 1e-4) << "tile " << tile;  // the ridge (1e-6) keeps it from exact
  }
}

TEST(RbfInterpolant, ReproducesLinearFunctionsEverywhere) {
  // r^3 with a linear polynomial reproduces any linear function exactly, between samples too.
  const auto samples = samples_of(linear, 800, 2);
  const RbfInterpolant s(samples);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(5, 95), z(0, 2);
  for (int i = 0; i < 200; ++i) {
    const double x = xy(rng), y = xy(rng), zz = z(rng);
    EXPECT_NEAR(s(x, y, zz), linear(x, y, zz), 1e-3);
  }
}

TEST(RbfInterpolant, ColumnsAgreeWithPointEvaluation) {
  const auto samples = samples_of(wave, 600, 4);
  const RbfInterpolant s(samples);
  const std::vector<cv::Point2f> xy{{10.5f, 20.25f}, {50.f, 50.f}, {99.f, 1.f}};
  const std::vector<double> zs{0.0, 1.0, 2.0};
  std::vector<float> values(xy.size() * zs.size());
  s.evaluate_columns(xy, zs, values);
  for (std::size_t i = 0; i < xy.size(); ++i)
    for (std::size_t k = 0; k < zs.size(); ++k) EXPECT_NEAR(values[i * 3 + k], s(xy[i].x, xy[i].y, zs[k]), 1e-5);
}

TEST(RbfInterpolant, RejectsTooFewOrNonFiniteSamples) {
  EXPECT_THROW(RbfInterpolant(std::vector<RbfSample>(3)), InputError);
  auto samples = samples_of(wave, 20, 5);
  samples[7].value = std::nan("");
  EXPECT_THROW(RbfInterpolant{samples}, InputError);
}

}  // namespace
}  // namespace celkit::contour
