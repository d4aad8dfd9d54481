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

// The rigid map applied to a displaced pixel q = x + u(x): phi(x) = rigid(q), as floats.
inline cv::Point2f rigid_at(const cv::Matx23d& r, double qx, double qy) {
  return {static_cast<float>(r(0, 0) * qx + r(0, 1) * qy + r(0, 2)),
          static_cast<float>(r(1, 0) * qx + r(1, 1) * qy + r(1, 2))};
}

// One level of the pyramid: the source with its gradients, the destination, and the weight of
// each pixel's difference from each side (empty: 1 everywhere).
struct Level {
  cv::Mat source, gx, gy, destination, source_weight, destination_weight;
};

// Everything one level's time steps need, so each step reads as the paper's equation.
class LevelSolver {
 public:
  LevelSolver(const Level& level, const cv::Matx23d& rigid, const ElasticOptions& o)
      : level_(level), rigid_(rigid), solver_(level.source.size(), o.mu, o.lambda) {}

  // phi(x) = rigid(x + u(x)) for every grid pixel x, into px_, py_ (reused from step to step).
  void positions(const cv::Mat& ux, const cv::Mat& uy) {
    const cv::Size size = ux.size();
    px_.create(size, CV_32F), py_.create(size, CV_32F);
    for (int y = 0; y < size.height; ++y) {
      const float* dx = ux.ptr<float>(y);
      const float* dy = uy.ptr<float>(y);
      float* ox = px_.ptr<float>(y);
      float* oy = py_.ptr<float>(y);
      for (int x = 0; x < size.width; ++x) {
        const cv::Point2f p = rigid_at(rigid_, x + dx[x], y + dy[x]);
        ox[x] = p.x, oy[x] = p.y;
      }
    }
  }

  // 1/2 sum of w (S(rigid(x + u(x))) - D(x))^2, with w the destination's weight at x times the
  // source's where x lands; the weighted residual w (S - D) is kept in `residual_`.
  double distance(const cv::Mat& ux, const cv::Mat& uy) {
    positions(ux, uy);
    cv::remap(level_.source, warped_, px_, py_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::subtract(warped_, level_.destination, difference_);
    if (level_.destination_weight.empty()) {
      residual_ = difference_;
      return 0.5 * residual_.dot(residual_);
    }
    cv::remap(level_.source_weight, weight_, px_, py_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::multiply(weight_, level_.destination_weight, weight_);
    cv::multiply(difference_, weight_, residual_);
    return 0.5 * residual_.dot(difference_);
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
  cv::Mat px_, py_, warped_, difference_, weight_, residual_, gx_, gy_;  // reused from step to step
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

// The padded grid: a margin on every side (so the sliding boundaries sit away from the picture),
// sides the DCT likes at every level of the pyramid.
struct Grid {
  int levels = 0;
  cv::Size size;
  cv::Point offset;  // of the picture in the grid
};

Grid padded_grid(cv::Size picture, int coarsest_side) {
  Grid g;
  while ((std::min(picture.width, picture.height) >> (g.levels + 1)) >= coarsest_side) ++g.levels;
  const int margin = std::max(8, std::max(picture.width, picture.height) / 32);
  g.size = {padded_side(picture.width + 2 * margin, g.levels), padded_side(picture.height + 2 * margin, g.levels)};
  g.offset = {margin, margin};
  return g;
}

// Both images scaled by sqrt(w) (w/2 (S - D)^2 = 1/2 (sqrt(w) S - sqrt(w) D)^2), padded onto the
// grid, and halved level by level.
std::vector<Level> image_pyramid(const cv::Mat& source, const cv::Mat& destination, const Grid& g, double data_weight,
                                 const cv::Mat& source_weight, const cv::Mat& destination_weight) {
  const auto pad = [&](const cv::Mat& image) {
    cv::Mat out;
    cv::copyMakeBorder(image, out, g.offset.y, g.size.height - image.rows - g.offset.y, g.offset.x,
                       g.size.width - image.cols - g.offset.x, cv::BORDER_REPLICATE);
    return out;
  };
  std::vector<Level> pyramid(g.levels + 1);
  const double scale = std::sqrt(data_weight);
  pyramid[0].source = pad(source * scale), pyramid[0].destination = pad(destination * scale);
  const bool weighted = !source_weight.empty();
  if (weighted) pyramid[0].source_weight = pad(source_weight), pyramid[0].destination_weight = pad(destination_weight);
  for (int l = 1; l <= g.levels; ++l) {
    cv::pyrDown(pyramid[l - 1].source, pyramid[l].source);
    cv::pyrDown(pyramid[l - 1].destination, pyramid[l].destination);
    if (!weighted) continue;
    cv::pyrDown(pyramid[l - 1].source_weight, pyramid[l].source_weight);
    cv::pyrDown(pyramid[l - 1].destination_weight, pyramid[l].destination_weight);
  }
  return pyramid;
}

// Coarse to fine: each level's time steps from the coarser level's field, doubled onto its grid;
// the field of the finest level solved is carried up to the full grid. Returns the steps taken.
int solve_coarse_to_fine(std::vector<Level>& pyramid, const Grid& g, const cv::Matx23d& rigid, const ElasticOptions& o,
                         cv::Mat& ux, cv::Mat& uy) {
  const int finest = std::min(o.finest_level, g.levels);
  ux = cv::Mat::zeros(pyramid[g.levels].source.size(), CV_32F), uy = ux.clone();
  int steps = 0;
  for (int l = g.levels; l >= finest; --l) {
    Level& level = pyramid[l];
    level.gx = gradient(level.source, true), level.gy = gradient(level.source, false);
    LevelSolver solver(level, rigid_on_grid(rigid, 1 << l, g.offset), o);
    steps += solver.solve(ux, uy, o);
    if (l > finest) {
      const cv::Size next = pyramid[l - 1].source.size();
      cv::resize(ux, ux, next, 0, 0, cv::INTER_LINEAR), ux *= 2;
      cv::resize(uy, uy, next, 0, 0, cv::INTER_LINEAR), uy *= 2;
    }
  }
  if (finest > 0) {
    const double up = 1 << finest;
    cv::resize(ux, ux, g.size, 0, 0, cv::INTER_LINEAR), ux *= up;
    cv::resize(uy, uy, g.size, 0, 0, cv::INTER_LINEAR), uy *= up;
  }
  return steps;
}

// A field that stops being finite or grows beyond the image's diagonal has diverged.
void check_field(const cv::Mat& displacement, cv::Size picture) {
  double lo = 0, hi = 0;
  cv::minMaxLoc(displacement.reshape(1), &lo, &hi);
  const double diagonal = std::hypot(picture.width, picture.height);
  if (!cv::checkRange(displacement) || std::max(-lo, hi) > diagonal) {
    throw NumericError("elastic registration: the displacement field diverged (largest displacement " +
                       std::to_string(std::max(-lo, hi)) + " px on a " + std::to_string(picture.width) + "x" +
                       std::to_string(picture.height) + " image)");
  }
}

}  // namespace

cv::Mat Registration::source_positions() const {
  cv::Mat out(displacement.size(), CV_32FC2);
  for (int y = 0; y < out.rows; ++y) {
    const cv::Vec2f* u = displacement.ptr<cv::Vec2f>(y);
    cv::Point2f* o = out.ptr<cv::Point2f>(y);
    for (int x = 0; x < out.cols; ++x) o[x] = rigid_at(rigid, x + u[x][0], y + u[x][1]);
  }
  return out;
}

Registration register_elastic(const cv::Mat& source, const cv::Mat& destination, const ElasticOptions& o,
                              const cv::Mat& source_weight, const cv::Mat& destination_weight) {
  if (source.empty() || source.type() != CV_32FC1 || destination.type() != CV_32FC1 ||
      source.size() != destination.size()) {
    throw InputError("elastic registration: needs two single-channel float images of one size");
  }
  const auto fits = [&](const cv::Mat& w) { return w.type() == CV_32FC1 && w.size() == source.size(); };
  if (source_weight.empty() != destination_weight.empty() ||
      (!source_weight.empty() && !(fits(source_weight) && fits(destination_weight)))) {
    throw InputError("elastic registration: the weights are two single-channel float images of the images' size, "
                     "or none");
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

  const Grid grid = padded_grid(source.size(), o.coarsest_side);
  std::vector<Level> pyramid = image_pyramid(source, destination, grid, o.data_weight, source_weight, destination_weight);
  cv::Mat ux, uy;
  result.iterations = solve_coarse_to_fine(pyramid, grid, result.rigid, o, ux, uy);
  const cv::Rect picture(grid.offset, source.size());
  cv::merge(std::vector<cv::Mat>{ux(picture), uy(picture)}, result.displacement);
  check_field(result.displacement, source.size());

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
