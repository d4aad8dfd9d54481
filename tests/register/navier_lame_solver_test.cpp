// The spectral Navier-Lame operator on its own eigenvectors: a curl-free mode has eigenvalue
// (lambda + 2 mu) s and a divergence-free one mu s, s = a^2 + b^2 (the grid symbols), so one
// implicit step and the elastic potential have closed forms.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/register/navier_lame_solver.h>

namespace celkit::registration {
namespace {

constexpr double kMu = 2, kLambda = 4;

struct Mode {
  cv::Mat ux, uy;
  double s;
};

// u = (p sin(kx) cos(ly), q cos(kx) sin(ly)) on the cell-centred grid, with (p, q) = (a, b)
// for the curl-free mode (a gradient) and (b, -a) for the divergence-free one.
Mode mode(cv::Size size, int k, int l, bool curl_free) {
  const double a = 2 * std::sin(CV_PI * k / (2.0 * size.width)), b = 2 * std::sin(CV_PI * l / (2.0 * size.height));
  const double p = curl_free ? a : b, q = curl_free ? b : -a;
  Mode m{cv::Mat(size, CV_32F), cv::Mat(size, CV_32F), a * a + b * b};
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double sx = std::sin(CV_PI * k * (x + 0.5) / size.width), cx = std::cos(CV_PI * k * (x + 0.5) / size.width);
      const double sy = std::sin(CV_PI * l * (y + 0.5) / size.height), cy = std::cos(CV_PI * l * (y + 0.5) / size.height);
      m.ux.at<float>(y, x) = static_cast<float>(p * sx * cy);
      m.uy.at<float>(y, x) = static_cast<float>(q * cx * sy);
    }
  }
  return m;
}

double squared_norm(const Mode& m) { return m.ux.dot(m.ux) + m.uy.dot(m.uy); }

TEST(NavierLameSolver, TransformsAreOrthonormalAndInvert) {
  const cv::Size size(24, 16);
  const NavierLameSolver solver(size, kMu, kLambda);
  cv::Mat ux(size, CV_32F), uy(size, CV_32F), bx, by;
  cv::randu(ux, -1, 1), cv::randu(uy, -1, 1);
  const auto s = solver.forward(ux, uy);
  EXPECT_NEAR(s.x.dot(s.x) + s.y.dot(s.y), ux.dot(ux) + uy.dot(uy), 1e-3);
  solver.inverse(s, bx, by);
  EXPECT_LT(cv::norm(bx, ux, cv::NORM_INF), 1e-5);
  EXPECT_LT(cv::norm(by, uy, cv::NORM_INF), 1e-5);
}

TEST(NavierLameSolver, EigenmodesHaveTheirClosedFormEnergyAndStep) {
  const cv::Size size(32, 20);
  const NavierLameSolver solver(size, kMu, kLambda);
  const double tau = 0.7;
  for (const auto [k, l] : {std::pair{3, 2}, std::pair{1, 7}, std::pair{31, 19}, std::pair{5, 0}}) {
    for (const bool curl_free : {true, false}) {
      if (l == 0 && !curl_free) continue;  // (b, -a) has no y-part to balance: not a pure mode
      const Mode m = mode(size, k, l, curl_free);
      const double eigen = (curl_free ? kLambda + 2 * kMu : kMu) * m.s;
      const auto spectrum = solver.forward(m.ux, m.uy);
      EXPECT_NEAR(solver.energy(spectrum), 0.5 * eigen * squared_norm(m), 1e-4 * squared_norm(m) * eigen)
          << k << "," << l << (curl_free ? " curl-free" : " divergence-free");
      // (I + tau L) u_new = u with f = 0: u_new = u / (1 + tau eigen).
      const auto zero = solver.forward(cv::Mat::zeros(size, CV_32F), cv::Mat::zeros(size, CV_32F));
      cv::Mat nx, ny;
      solver.inverse(solver.implicit_step(spectrum, zero, tau), nx, ny);
      EXPECT_LT(cv::norm(nx, m.ux / (1 + tau * eigen), cv::NORM_INF), 1e-5);
      EXPECT_LT(cv::norm(ny, m.uy / (1 + tau * eigen), cv::NORM_INF), 1e-5);
    }
  }
}

TEST(NavierLameSolver, RejectsOddGridsAndBadMaterials) {
  EXPECT_THROW(NavierLameSolver(cv::Size(15, 16), kMu, kLambda), InputError);
  EXPECT_THROW(NavierLameSolver(cv::Size(16, 16), 0, kLambda), InputError);
  EXPECT_THROW(NavierLameSolver(cv::Size(16, 16), 1, -2), InputError);
}

}  // namespace
}  // namespace celkit::registration
