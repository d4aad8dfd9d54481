#pragma once
// The elastic operator of the Navier-Lame equation (Wirtz et al. 2004, as cited in de Juan &
// Bodenheimer Sec. 4.3),
//     L u = -(mu Lap u + (lambda + mu) grad div u),
// solved in closed form on a regular grid by its eigenvectors (Fischer & Modersitzki's fast
// elastic registration). With sliding boundaries (the normal displacement is zero on the
// border, the tangential one free) the x-component expands in sin(kx) cos(ly) and the
// y-component in cos(kx) sin(ly), and L becomes one 2x2 block per frequency (k, l):
//     L(k, l) = mu (a^2 + b^2) I + (lambda + mu) [a^2 ab; ab b^2],
// a = 2 sin(pi k / 2N), b = 2 sin(pi l / 2M) the symbols of the grid's difference operators.
// The sine transforms are cosine transforms of the samples with alternating signs, so two
// OpenCV DCTs per component do all the work.
//
// Grids are in pixels (spacing 1), y down; a field is two CV_32F planes of the grid's size.
#include <vector>

#include <opencv2/core/mat.hpp>

namespace celkit::registration {

// Not thread-safe: one solver per thread (it keeps scratch buffers).
class NavierLameSolver {
 public:
  // Throws InputError unless both sides are even and at least 2 (OpenCV's DCT), or if
  // mu <= 0 or lambda + mu <= 0.
  NavierLameSolver(cv::Size size, double mu, double lambda);

  // The field's coefficients in the operator's eigenbasis (orthonormal transforms).
  struct Spectrum {
    cv::Mat x, y;
  };
  // The outputs are reused when they already have the grid's size (no allocation per step).
  void forward(const cv::Mat& ux, const cv::Mat& uy, Spectrum& out) const;
  Spectrum forward(const cv::Mat& ux, const cv::Mat& uy) const;
  void inverse(const Spectrum& s, cv::Mat& ux, cv::Mat& uy) const;

  // One semi-implicit time step of the gradient flow du/dt = -L u + f:
  //     (I + tau L) u_new = u + tau f,
  // given the spectra of u and f; returns the spectrum of u_new.
  void implicit_step(const Spectrum& u, const Spectrum& f, double tau, Spectrum& out) const;
  Spectrum implicit_step(const Spectrum& u, const Spectrum& f, double tau) const;

  // The elastic potential 1/2 <u, L u> of a field given by its spectrum.
  double energy(const Spectrum& u) const;

  cv::Size size() const { return size_; }

 private:
  cv::Size size_;
  double mu_, nu_;  // mu and lambda + mu
  // The symbols by column (a, x direction) and by row (b, y direction), for the x-component
  // (sine in x: k = n - c; cosine in y: l = r) and the y-component (k = c; l = m - r).
  std::vector<double> ax_, bx_, ay_, by_;
  mutable cv::Mat scratch_x_, scratch_y_;  // sign-alternated copies for the transforms
};

}  // namespace celkit::registration
