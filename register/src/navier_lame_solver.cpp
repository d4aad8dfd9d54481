#include <celkit/register/navier_lame_solver.h>

#include <cmath>

#include <opencv2/core.hpp>

#include <celkit/core/error.h>

namespace celkit::registration {
namespace {

// Multiplies every other column (along x) or row (along y) by -1: a sine transform of the
// samples is then the cosine transform of the result, with frequency k = N - c at index c.
void alternate_signs(cv::Mat& m, bool along_x) {
  for (int r = 0; r < m.rows; ++r) {
    float* row = m.ptr<float>(r);
    if (along_x) {
      for (int c = 1; c < m.cols; c += 2) row[c] = -row[c];
    } else if (r % 2 == 1) {
      for (int c = 0; c < m.cols; ++c) row[c] = -row[c];
    }
  }
}

}  // namespace

NavierLameSolver::NavierLameSolver(cv::Size size, double mu, double lambda) : size_(size), mu_(mu), nu_(lambda + mu) {
  if (size.width < 2 || size.height < 2 || size.width % 2 || size.height % 2) {
    throw InputError("elastic registration: the grid must have even sides of at least 2, not " +
                     std::to_string(size.width) + "x" + std::to_string(size.height));
  }
  if (!(mu > 0) || !(lambda + mu > 0)) {
    throw InputError("elastic registration: needs mu > 0 and lambda + mu > 0 (mu = " + std::to_string(mu) +
                     ", lambda = " + std::to_string(lambda) + ")");
  }
  const int n = size.width, m = size.height;
  const auto symbol = [](int k, int count) { return 2.0 * std::sin(CV_PI * k / (2.0 * count)); };
  for (int c = 0; c < n; ++c) ax_.push_back(symbol(n - c, n)), ay_.push_back(symbol(c, n));
  for (int r = 0; r < m; ++r) bx_.push_back(symbol(r, m)), by_.push_back(symbol(m - r, m));
}

void NavierLameSolver::forward(const cv::Mat& ux, const cv::Mat& uy, Spectrum& s) const {
  CV_Assert(ux.size() == size_ && uy.size() == size_ && ux.type() == CV_32F && uy.type() == CV_32F);
  ux.copyTo(scratch_x_), uy.copyTo(scratch_y_);
  alternate_signs(scratch_x_, true);
  alternate_signs(scratch_y_, false);
  cv::dct(scratch_x_, s.x);
  cv::dct(scratch_y_, s.y);
}

NavierLameSolver::Spectrum NavierLameSolver::forward(const cv::Mat& ux, const cv::Mat& uy) const {
  Spectrum s;
  forward(ux, uy, s);
  return s;
}

void NavierLameSolver::inverse(const Spectrum& s, cv::Mat& ux, cv::Mat& uy) const {
  cv::dct(s.x, ux, cv::DCT_INVERSE);
  cv::dct(s.y, uy, cv::DCT_INVERSE);
  alternate_signs(ux, true);
  alternate_signs(uy, false);
}

// The x-coefficient at (r, c) with r, c >= 1 has frequency (n - c, r); its y-partner with the
// same frequency sits at (m - r, n - c). Row 0 or column 0 of x, and row 0 or column 0 of y,
// have no partner (the partner's basis vector vanishes on the grid).
void NavierLameSolver::implicit_step(const Spectrum& u, const Spectrum& f, double tau, Spectrum& out) const {
  const int n = size_.width, m = size_.height;
  out.x.create(m, n, CV_32F), out.y.create(m, n, CV_32F);
  for (int r = 0; r < m; ++r) {
    const double b = bx_[r];
    const float* ux = u.x.ptr<float>(r);
    const float* fx = f.x.ptr<float>(r);
    float* ox = out.x.ptr<float>(r);
    const int rp = (m - r) % m;  // the partner row in y
    const float* uy = u.y.ptr<float>(rp);
    const float* fy = f.y.ptr<float>(rp);
    float* oy = out.y.ptr<float>(rp);
    for (int c = 0; c < n; ++c) {
      const double a = ax_[c], s = a * a + b * b;
      const double rhs_x = ux[c] + tau * fx[c];
      if (r == 0 || c == 0) {
        ox[c] = static_cast<float>(rhs_x / (1 + tau * (mu_ * s + nu_ * a * a)));
        continue;
      }
      const int cp = n - c;
      const double rhs_y = uy[cp] + tau * fy[cp];
      const double m11 = 1 + tau * (mu_ * s + nu_ * a * a), m22 = 1 + tau * (mu_ * s + nu_ * b * b);
      const double m12 = tau * nu_ * a * b, det = m11 * m22 - m12 * m12;
      ox[c] = static_cast<float>((m22 * rhs_x - m12 * rhs_y) / det);
      oy[cp] = static_cast<float>((m11 * rhs_y - m12 * rhs_x) / det);
    }
  }
  // The unpartnered y-coefficients: row 0 (l = m) and column 0 (k = 0).
  const auto lone_y = [&](int r, int c) {
    const double a = ay_[c], b = by_[r], s = a * a + b * b;
    out.y.at<float>(r, c) =
        static_cast<float>((u.y.at<float>(r, c) + tau * f.y.at<float>(r, c)) / (1 + tau * (mu_ * s + nu_ * b * b)));
  };
  for (int c = 0; c < n; ++c) lone_y(0, c);
  for (int r = 1; r < m; ++r) lone_y(r, 0);
}

NavierLameSolver::Spectrum NavierLameSolver::implicit_step(const Spectrum& u, const Spectrum& f, double tau) const {
  Spectrum out;
  implicit_step(u, f, tau, out);
  return out;
}

double NavierLameSolver::energy(const Spectrum& u) const {
  const int n = size_.width, m = size_.height;
  double e = 0;
  for (int r = 0; r < m; ++r) {
    const double b = bx_[r];
    const float* ux = u.x.ptr<float>(r);
    const int rp = (m - r) % m;
    const float* uy = u.y.ptr<float>(rp);
    for (int c = 0; c < n; ++c) {
      const double a = ax_[c], s = a * a + b * b, x = ux[c];
      if (r == 0 || c == 0) {
        e += (mu_ * s + nu_ * a * a) * x * x;
        continue;
      }
      const double y = uy[n - c];
      e += (mu_ * s + nu_ * a * a) * x * x + 2 * nu_ * a * b * x * y + (mu_ * s + nu_ * b * b) * y * y;
    }
  }
  const auto lone_y = [&](int r, int c) {
    const double a = ay_[c], b = by_[r], y = u.y.at<float>(r, c);
    e += (mu_ * (a * a + b * b) + nu_ * b * b) * y * y;
  };
  for (int c = 0; c < n; ++c) lone_y(0, c);
  for (int r = 1; r < m; ++r) lone_y(r, 0);
  return 0.5 * e;
}

}  // namespace celkit::registration
