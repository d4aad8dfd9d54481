#pragma once
// Non-rigid elastic registration of two images (de Juan & Bodenheimer Sec. 4.3, after Wirtz et
// al. 2004): a rigid pre-alignment (rotation and translation), then the displacement field u that
// minimises
//     1/2 sum (S(P(x + u(x))) - D(x))^2  +  elastic potential of u (mu, lambda),
// i.e. solves the Navier-Lame equation mu Lap u + (lambda + mu) grad div u + f(u) = 0 with f the
// force of the distance measure, by semi-implicit time steps of its gradient flow, coarse to fine.
//
// Images are single-channel CV_32F luminance in [0, 1], of one size; pixels, y down. The
// distances reported are 1/2 sum (S - D)^2 in these units, whatever the data weight.
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace celkit::registration {

struct ElasticOptions {
  double mu = 2.0;       // Lame's shear modulus (Sec. 4.3's default)
  double lambda = 4.0;   // Lame's first parameter (Sec. 4.3's default)
  // w in the distance w/2 sum (S - D)^2 (luminance in [0, 1]): how much the picture weighs
  // against mu and lambda, which the paper fixes but for images of unstated scale. Measured on
  // a known 7 px warp of a kid frame (mean endpoint error): w = 1: 0.74 px, 16: 0.45 px,
  // 256: 0.70 px, 4096: 1.13 px, 65025 (8-bit grey levels): 1.21 px.
  double data_weight = 16.0;
  bool rigid = true;     // pre-align by a rotation and translation (ECC) before the elastic steps
  int coarsest_side = 24;   // the pyramid stops when the shorter side would fall below this, px
  int finest_level = 1;     // 0: the field is solved up to full resolution; k: up to 1/2^k, then upsampled
  int max_iterations = 150;  // time steps per level at most
  // A level stops when a step lowers the energy by less than this fraction. 3e-3 against 1e-3:
  // the kid pair in 27 steps instead of about 40, the same inbetween (21.36 dB on frame 30).
  double relative_decrease = 3e-3;
};

struct Registration {
  // Destination pixel x corresponds to source position rigid(x + u(x)): S(rigid(x + u)) ~ D(x).
  cv::Matx23d rigid = cv::Matx23d(1, 0, 0, 0, 1, 0);  // destination -> source, pixels
  cv::Point2d pivot;         // where the rigid motion is taken to turn about when interpolated
  cv::Mat displacement;      // CV_32FC2, the destination's size: u, pixels
  double distance_before = 0;  // 1/2 sum of squared differences with no transform at all
  double distance_rigid = 0;   // the same after the rigid pre-alignment only
  double distance_after = 0;   // the same after the whole transform
  int iterations = 0;          // time steps taken, all levels

  // Per destination pixel, the source position rigid(x + u(x)) (CV_32FC2), for cv::remap.
  cv::Mat source_positions() const;
};

// Registers `source` onto `destination`. Throws InputError if the images are not CV_32FC1 of
// one non-empty size, NumericError if the field stops being finite or grows beyond the image.
//
// Weights (CV_32F in [0, 1], the images' size; both or neither) say how much each pixel's
// difference counts: the distance becomes 1/2 sum w_D(x) w_S(rigid(x + u)) (S - D)^2, so a pixel
// of weight 0 in either image (hidden behind another layer, say) pulls nothing, and the field
// there follows the elastic potential from its neighbours. The rigid pre-alignment and the
// distances reported are unweighted.
Registration register_elastic(const cv::Mat& source, const cv::Mat& destination, const ElasticOptions& options = {},
                              const cv::Mat& source_weight = {}, const cv::Mat& destination_weight = {});

// Any celkit image (grey, grey+alpha, RGB, RGBA; 8/16-bit or float) as the luminance the
// registration works on: Rec. 709 luma in [0, 1], alpha composited over white.
cv::Mat registration_luminance(const cv::Mat& image);

// The same for a premultiplied RGBA CV_32FC4 texture.
cv::Mat luminance_over_white(const cv::Mat& premultiplied);

}  // namespace celkit::registration
