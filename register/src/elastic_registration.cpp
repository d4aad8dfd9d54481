#include <celkit/register/elastic_registration.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/rgba.h>
#include <celkit/register/navier_lame_solver.h>
#include <celkit/register/rigid_prealignment.h>

namespace celkit::registration {
namespace {

constexpr int kMaxStepRetries = 8;
// The smooth modes relax at rate 1 / (1 + tau mu s): they need tau of the order of 1 / (mu s)
// for the longest waves, hundreds at the coarsest level. The explicit force is stable while
// tau |grad S|^2 < 2; the energy check catches the steps that are not.
constexpr double kInitialTimeStep = 50.0;
constexpr double kTimeStepGrowth = 2.0;
constexpr double kMaxTimeStep = 1e5;

// A rigid map x -> R x + t in the coordinates of a grid scaled by 1/scale about pixel centres
// (pyrDown's convention) and shifted by `offset` (the padding).
cv::Matx23d rigid_on_grid(const cv::Matx23d& p, double scale, cv::Point2d offset) {
  // image x = scale * g + e - offset, with e = (scale - 1) / 2; grid g = (x + offset - e) / scale.
  const double e = (scale - 1) / 2;
  const cv::Point2d shift(offset.x - e, offset.y - e);  // image -> grid before scaling
  const cv::Point2d back(-shift.x, -shift.y);
  // P_g(g) = (P(scale g - shift) + shift) / scale
  const double tx = (p(0, 0) * back.x + p(0, 1) * back.y + p(0, 2) + shift.x) / scale;
  const double ty = (p(1, 0) * back.x + p(1, 1) * back.y + p(1, 2) + shift.y) / scale;
  return {p(0, 0), p(0, 1), tx, p(1, 0), p(1, 1), ty};
}

// One level of the pyramid: the source with its gradients, and the destination.
struct Level {
  cv::Mat source, gx, gy, destination;
};

// Everything one level's time steps need, so each step reads as the paper's equation.
class LevelSolver {
 public:
  LevelSolver(const Level& level, const cv::Matx23d& rigid, const ElasticOptions& o)
      : level_(level), rigid_(rigid), solver_(level.source.size(), o.mu, o.lambda) {}

  // The source at rigid(x + u(x)) for every grid pixel x.
  void positions(const cv::Mat& ux, const cv::Mat& uy, cv::Mat& px, cv::Mat& py) const {
    const cv::Size size = ux.size();
    px.create(size, CV_32F), py.create(size, CV_32F);
    const auto& r = rigid_;
    for (int y = 0; y < size.height; ++y) {
      const float* dx = ux.ptr<float>(y);
      const float* dy = uy.ptr<float>(y);
      float* ox = px.ptr<float>(y);
      float* oy = py.ptr<float>(y);
      for (int x = 0; x < size.width; ++x) {
        const double qx = x + dx[x], qy = y + dy[x];
        ox[x] = static_cast<float>(r(0, 0) * qx + r(0, 1) * qy + r(0, 2));
        oy[x] = static_cast<float>(r(1, 0) * qx + r(1, 1) * qy + r(1, 2));
      }
    }
  }

  // 1/2 sum of squared differences of the warped source; the residual is kept in `residual_`.
  double distance(const cv::Mat& ux, const cv::Mat& uy) {
    positions(ux, uy, px_, py_);
    cv::remap(level_.source, warped_, px_, py_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::subtract(warped_, level_.destination, residual_);
    return 0.5 * residual_.dot(residual_);
  }

  // The force f = -(S(phi) - D) d S(phi)/du at the positions of the last distance() call:
  // the chain rule through the rigid map turns the image gradient by R^T.
  void force(cv::Mat& fx, cv::Mat& fy) {
    cv::Mat &gx = gx_, &gy = gy_;
    cv::remap(level_.gx, gx, px_, py_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::remap(level_.gy, gy, px_, py_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    const auto& r = rigid_;
    fx.create(gx.size(), CV_32F), fy.create(gx.size(), CV_32F);
    for (int y = 0; y < gx.rows; ++y) {
      const float* ax = gx.ptr<float>(y);
      const float* ay = gy.ptr<float>(y);
      const float* res = residual_.ptr<float>(y);
      float* ox = fx.ptr<float>(y);
      float* oy = fy.ptr<float>(y);
      for (int x = 0; x < gx.cols; ++x) {
        ox[x] = static_cast<float>(-res[x] * (r(0, 0) * ax[x] + r(1, 0) * ay[x]));
        oy[x] = static_cast<float>(-res[x] * (r(0, 1) * ax[x] + r(1, 1) * ay[x]));
      }
    }
  }

  // Time steps of (I + tau L) u_new = u + tau f(u) until a step lowers the total energy
  // (distance + elastic potential) by less than the options' fraction. A step that raises the
  // energy is taken again with a quarter of the time step; a step accepted at once lets the
  // next one grow.
  int solve(cv::Mat& ux, cv::Mat& uy, const ElasticOptions& o) {
    double tau = kInitialTimeStep / o.data_weight;
    NavierLameSolver::Spectrum u, f, next;
    solver_.forward(ux, uy, u);
    double energy = distance(ux, uy) + solver_.energy(u);
    cv::Mat fx, fy, nx, ny;
    int steps = 0;
    while (steps < o.max_iterations && energy > 0) {
      force(fx, fy);
      solver_.forward(fx, fy, f);
      const double before = energy;
      bool accepted = false, shortened = false;
      for (int retry = 0; retry < kMaxStepRetries && !accepted; ++retry) {
        solver_.implicit_step(u, f, tau, next);
        solver_.inverse(next, nx, ny);
        const double e = distance(nx, ny) + solver_.energy(next);
        if (!std::isfinite(e)) throw NumericError("elastic registration: the displacement field is not finite");
        if (e < energy) {
          energy = e, accepted = true;
          std::swap(u, next);
          std::swap(ux, nx), std::swap(uy, ny);
        } else {
          tau /= 4, shortened = true;
        }
      }
      if (!accepted) {  // no time step lowers the energy: this level is done
        distance(ux, uy);  // the residual of the field kept, for the next force
        break;
      }
      ++steps;
      if (shortened) continue;
      if (before - energy < o.relative_decrease * before) break;
      tau = std::min(kTimeStepGrowth * tau, kMaxTimeStep);
    }
    return steps;
  }

 private:
  const Level& level_;
  cv::Matx23d rigid_;
  NavierLameSolver solver_;
  cv::Mat px_, py_, warped_, residual_, gx_, gy_;  // reused from step to step
};

cv::Mat gradient(const cv::Mat& image, bool along_x) {
  cv::Mat g;
  cv::Sobel(image, g, CV_32F, along_x ? 1 : 0, along_x ? 0 : 1, 1, 0.5, 0, cv::BORDER_REPLICATE);
  return g;
}

// An even side that OpenCV's DCT handles fast at every level: m 2^levels, m even with small factors.
int padded_side(int side, int levels) {
  const int unit = 1 << (levels + 1);
  return 2 * cv::getOptimalDFTSize((side + unit - 1) / unit) * (1 << levels);
}

double half_ssd(const cv::Mat& a, const cv::Mat& b) {
  const cv::Mat d = a - b;
  return 0.5 * d.dot(d);
}

}  // namespace

cv::Mat Registration::source_positions() const {
  cv::Mat out(displacement.size(), CV_32FC2);
  const auto& r = rigid;
  for (int y = 0; y < out.rows; ++y) {
    const cv::Vec2f* u = displacement.ptr<cv::Vec2f>(y);
    cv::Vec2f* o = out.ptr<cv::Vec2f>(y);
    for (int x = 0; x < out.cols; ++x) {
      const double qx = x + u[x][0], qy = y + u[x][1];
      o[x] = {static_cast<float>(r(0, 0) * qx + r(0, 1) * qy + r(0, 2)),
              static_cast<float>(r(1, 0) * qx + r(1, 1) * qy + r(1, 2))};
    }
  }
  return out;
}

Registration register_elastic(const cv::Mat& source, const cv::Mat& destination, const ElasticOptions& o) {
  if (source.empty() || source.type() != CV_32FC1 || destination.type() != CV_32FC1 ||
      source.size() != destination.size()) {
    throw InputError("elastic registration: needs two single-channel float images of one size");
  }
  if (o.max_iterations < 1 || o.coarsest_side < 2 || o.finest_level < 0 || !(o.relative_decrease > 0) || !(o.data_weight > 0)) {
    throw InputError("elastic registration: bad options (iterations >= 1, coarsest side >= 2, finest level >= 0, "
                     "relative decrease > 0, data weight > 0)");
  }
  Registration result;
  result.distance_before = half_ssd(source, destination);
  if (o.rigid) {
    const RigidAlignment rigid = rigid_prealignment(source, destination);
    result.rigid = rigid.destination_to_source;
    result.pivot = rigid.pivot;
  } else {
    result.pivot = cv::Point2d((source.cols - 1) / 2.0, (source.rows - 1) / 2.0);
  }

  // The grid: a margin on every side (so the sliding boundaries sit away from the picture),
  // sides the DCT likes at every level.
  int levels = 0;
  while ((std::min(source.cols, source.rows) >> (levels + 1)) >= o.coarsest_side) ++levels;
  const int margin = std::max(8, std::max(source.cols, source.rows) / 32);
  const cv::Size grid(padded_side(source.cols + 2 * margin, levels), padded_side(source.rows + 2 * margin, levels));
  const cv::Point offset(margin, margin);
  const auto pad = [&](const cv::Mat& image) {
    cv::Mat out;
    cv::copyMakeBorder(image, out, offset.y, grid.height - image.rows - offset.y, offset.x,
                       grid.width - image.cols - offset.x, cv::BORDER_REPLICATE);
    return out;
  };
  std::vector<Level> pyramid(levels + 1);
  const double scale = std::sqrt(o.data_weight);  // w/2 (S - D)^2 = 1/2 (sqrt(w) S - sqrt(w) D)^2
  pyramid[0].source = pad(source * scale), pyramid[0].destination = pad(destination * scale);
  for (int l = 1; l <= levels; ++l) {
    cv::pyrDown(pyramid[l - 1].source, pyramid[l].source);
    cv::pyrDown(pyramid[l - 1].destination, pyramid[l].destination);
  }

  const int finest = std::min(o.finest_level, levels);
  cv::Mat ux = cv::Mat::zeros(pyramid[levels].source.size(), CV_32F), uy = ux.clone();
  for (int l = levels; l >= finest; --l) {
    Level& level = pyramid[l];
    level.gx = gradient(level.source, true), level.gy = gradient(level.source, false);
    LevelSolver solver(level, rigid_on_grid(result.rigid, 1 << l, offset), o);
    result.iterations += solver.solve(ux, uy, o);
    if (l > finest) {
      const cv::Size next = pyramid[l - 1].source.size();
      cv::resize(ux, ux, next, 0, 0, cv::INTER_LINEAR), ux *= 2;
      cv::resize(uy, uy, next, 0, 0, cv::INTER_LINEAR), uy *= 2;
    }
  }
  if (finest > 0) {
    const double up = 1 << finest;
    cv::resize(ux, ux, grid, 0, 0, cv::INTER_LINEAR), ux *= up;
    cv::resize(uy, uy, grid, 0, 0, cv::INTER_LINEAR), uy *= up;
  }
  const cv::Rect picture(offset, source.size());
  cv::merge(std::vector<cv::Mat>{ux(picture), uy(picture)}, result.displacement);

  double lo = 0, hi = 0;
  cv::minMaxLoc(result.displacement.reshape(1), &lo, &hi);
  const double diagonal = std::hypot(source.cols, source.rows);
  if (!cv::checkRange(result.displacement) || std::max(-lo, hi) > diagonal) {
    throw NumericError("elastic registration: the displacement field diverged (largest displacement " +
                       std::to_string(std::max(-lo, hi)) + " px on a " + std::to_string(source.cols) + "x" +
                       std::to_string(source.rows) + " image)");
  }
  cv::Mat warped;
  cv::warpAffine(source, warped, cv::Mat(result.rigid), source.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
  result.distance_rigid = half_ssd(warped, destination);
  cv::remap(source, warped, result.source_positions(), cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  result.distance_after = half_ssd(warped, destination);
  return result;
}

cv::Mat luminance_over_white(const cv::Mat& premultiplied) {
  CV_Assert(premultiplied.type() == CV_32FC4);
  cv::Mat out(premultiplied.size(), CV_32F);
  for (int y = 0; y < out.rows; ++y) {
    const cv::Vec4f* p = premultiplied.ptr<cv::Vec4f>(y);
    float* o = out.ptr<float>(y);
    for (int x = 0; x < out.cols; ++x) o[x] = 0.2126f * p[x][0] + 0.7152f * p[x][1] + 0.0722f * p[x][2] + 1 - p[x][3];
  }
  return out;
}

cv::Mat registration_luminance(const cv::Mat& image) { return luminance_over_white(premultiply(straight_rgba(image))); }

}  // namespace celkit::registration
