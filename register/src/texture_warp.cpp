#include <celkit/register/texture_warp.h>

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>

namespace celkit::registration {
namespace {

constexpr int kFixedPointIterations = 6;

// Q_s^-1 as an affine map: the inverse of R((1 - s) theta)(x - p) + p + (1 - s) d.
cv::Matx23d inverse_partial_rigid(const Registration& r, double s) {
  const double theta = std::atan2(r.rigid(1, 0), r.rigid(0, 0)) * (1 - s);
  const cv::Point2d p = r.pivot;
  const cv::Point2d d(r.rigid(0, 0) * p.x + r.rigid(0, 1) * p.y + r.rigid(0, 2) - p.x,
                      r.rigid(1, 0) * p.x + r.rigid(1, 1) * p.y + r.rigid(1, 2) - p.y);
  const double c = std::cos(theta), sn = std::sin(theta);
  // x = R^T (y - p - (1 - s) d) + p
  const cv::Point2d q(p.x + (1 - s) * d.x, p.y + (1 - s) * d.y);
  return {c, sn, p.x - (c * q.x + sn * q.y), -sn, c, p.y - (-sn * q.x + c * q.y)};
}

}  // namespace

cv::Mat intermediate_positions(const Registration& r, double s, cv::Rect output) {
  if (!(s >= 0 && s <= 1)) throw InputError("texture warp: time " + std::to_string(s) + " is outside [0, 1]");
  const cv::Matx23d q = inverse_partial_rigid(r, s);
  // z = Q_s^-1(y) for every output pixel, then x = z - (1 - s) u(x), starting from x = z.
  cv::Mat zx(output.size(), CV_32F), zy(output.size(), CV_32F);
  for (int row = 0; row < output.height; ++row) {
    float* ox = zx.ptr<float>(row);
    float* oy = zy.ptr<float>(row);
    const double y = output.y + row;
    for (int col = 0; col < output.width; ++col) {
      const double x = output.x + col;
      ox[col] = static_cast<float>(q(0, 0) * x + q(0, 1) * y + q(0, 2));
      oy[col] = static_cast<float>(q(1, 0) * x + q(1, 1) * y + q(1, 2));
    }
  }
  std::vector<cv::Mat> u;
  cv::split(r.displacement, u);
  cv::Mat xx = zx.clone(), xy = zy.clone(), ux, uy;
  const float k = static_cast<float>(1 - s);
  for (int i = 0; i < kFixedPointIterations && k > 0; ++i) {
    cv::remap(u[0], ux, xx, xy, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::remap(u[1], uy, xx, xy, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::scaleAdd(ux, -k, zx, xx);
    cv::scaleAdd(uy, -k, zy, xy);
  }
  // phi(x) = P(x + u(x))
  cv::remap(u[0], ux, xx, xy, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::remap(u[1], uy, xx, xy, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::Mat out(output.size(), CV_32FC2);
  const auto& p = r.rigid;
  for (int row = 0; row < output.height; ++row) {
    const float* ax = xx.ptr<float>(row);
    const float* ay = xy.ptr<float>(row);
    const float* dx = ux.ptr<float>(row);
    const float* dy = uy.ptr<float>(row);
    cv::Vec2f* o = out.ptr<cv::Vec2f>(row);
    for (int col = 0; col < output.width; ++col) {
      const double x = ax[col] + dx[col], y = ay[col] + dy[col];
      o[col] = {static_cast<float>(p(0, 0) * x + p(0, 1) * y + p(0, 2)),
                static_cast<float>(p(1, 0) * x + p(1, 1) * y + p(1, 2))};
    }
  }
  return out;
}

cv::Mat warp_texture(const cv::Mat& texture, const cv::Mat& positions) {
  CV_Assert(texture.depth() == CV_32F && positions.type() == CV_32FC2);
  cv::Mat out;
  cv::remap(texture, out, positions, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

}  // namespace celkit::registration
