#pragma once
// The intermediate image along a registration (de Juan & Bodenheimer Sec. 4.3: the
// transformation "applied to generate an intermediate image", the texture for the inbetween
// contour). The destination's pixel x sits in the source at phi(x) = P(x + u(x)). At time s in
// [0, 1] (0 = the source, 1 = the destination) the same material point sits at
//     p_s(x) = Q_s(x + (1 - s) u(x)),
// Q_s being the rigid P taken (1 - s) of the way: the rotation angle and the translation of the
// pivot scaled by 1 - s. The image at s carries the source's colour, I_s(p_s(x)) = S(phi(x)).
// It is drawn backwards: each output pixel y finds its x from x + (1 - s) u(x) = Q_s^-1(y) by
// fixed-point iteration, then reads the source at phi(x).
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <celkit/register/elastic_registration.h>

namespace celkit::registration {

// For each pixel of `output` (a rectangle in the registration's pixel frame, which may reach
// beyond it: the field is held constant outside), the source position to read at time s.
// CV_32FC2 of output's size, in the source's pixel coordinates.
cv::Mat intermediate_positions(const Registration& registration, double s, cv::Rect output);

// A texture (any channels, CV_32F, premultiplied by alpha so that edges do not bleed) read at
// `positions` with bilinear interpolation; outside the texture everything is 0 (transparent).
cv::Mat warp_texture(const cv::Mat& texture, const cv::Mat& positions);

}  // namespace celkit::registration
