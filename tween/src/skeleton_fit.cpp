#include <celkit/tween/skeleton_fit.h>

#include <algorithm>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace celkit::tween {
namespace {

cv::Point2d perp(cv::Point2d d) { return {-d.y, d.x}; }

// Below this ratio of Q's singular values the attached points span no area.
constexpr double kFlatCloud = 1e-6;
// Trimmed least squares: points further from the fitted bone's motion than kTrimMedians times
// the median residual (and than kTrimFloor px) are dropped and the bone fitted again.
constexpr int kTrimRounds = 4;
constexpr double kTrimMedians = 3.0, kTrimFloor = 2.0;

// The similarity fallback: unknowns (J0.x, J0.y, d.x, d.y), two equations per point.
std::optional<std::pair<cv::Point2d, cv::Point2d>> fit_similarity(const std::vector<BoneCorrespondence>& points) {
  cv::Mat m(static_cast<int>(2 * points.size()), 4, CV_64F), rhs(m.rows, 1, CV_64F);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& [s, q] = points[i];
    const int r = static_cast<int>(2 * i);
    const double rows[2][4] = {{1, 0, s.x, -s.y}, {0, 1, s.y, s.x}};
    for (int k = 0; k < 2; ++k)
      for (int c = 0; c < 4; ++c) m.at<double>(r + k, c) = rows[k][c];
    rhs.at<double>(r) = q.x, rhs.at<double>(r + 1) = q.y;
  }
  cv::Mat w;
  cv::SVD::compute(m, w);
  if (w.at<double>(3) <= kFlatCloud * w.at<double>(0)) return std::nullopt;
  cv::Mat x;
  cv::solve(m, rhs, x, cv::DECOMP_SVD);
  const cv::Point2d j0(x.at<double>(0), x.at<double>(1)), d(x.at<double>(2), x.at<double>(3));
  return std::pair{j0, j0 + d};
}

// Eqs. 2-4 once, on all the points.
std::optional<std::pair<cv::Point2d, cv::Point2d>> fit_affine(const std::vector<BoneCorrespondence>& points) {
  if (points.size() < 2) return std::nullopt;
  // Eq. 3: Q a_x = s_x and Q a_y = s_y, one row (q_x, q_y, 1) per point; eq. 4 solved by SVD.
  cv::Mat q(static_cast<int>(points.size()), 3, CV_64F), s(q.rows, 2, CV_64F);
  for (int i = 0; i < q.rows; ++i) {
    q.at<double>(i, 0) = points[i].q.x, q.at<double>(i, 1) = points[i].q.y, q.at<double>(i, 2) = 1;
    s.at<double>(i, 0) = points[i].s.x, s.at<double>(i, 1) = points[i].s.y;
  }
  // Centred, so that the test for a flat cloud does not depend on where the drawing lies.
  cv::Mat centred = q.colRange(0, 2) - cv::repeat(cv::Mat(cv::Matx12d(cv::mean(q.col(0))[0], cv::mean(q.col(1))[0])), q.rows, 1);
  cv::Mat w;
  cv::SVD::compute(centred, w);
  if (points.size() < 3 || w.at<double>(1) <= kFlatCloud * w.at<double>(0)) return fit_similarity(points);
  cv::Mat a;
  cv::solve(q, s, a, cv::DECOMP_SVD);  // 3 x 2: columns a_x, a_y
  const cv::Matx33d affine(a.at<double>(0, 0), a.at<double>(1, 0), a.at<double>(2, 0),
                           a.at<double>(0, 1), a.at<double>(1, 1), a.at<double>(2, 1), 0, 0, 1);
  const double det = affine(0, 0) * affine(1, 1) - affine(0, 1) * affine(1, 0);
  if (std::abs(det) < 1e-12) return fit_similarity(points);
  const cv::Matx33d inverse = affine.inv();
  const cv::Vec3d b1 = inverse * cv::Vec3d(0, 0, 1), b2 = inverse * cv::Vec3d(1, 0, 1);
  return std::pair{cv::Point2d(b1[0], b1[1]), cv::Point2d(b2[0], b2[1])};
}

// Where the trimming starts without a guess: the bone's similarity (skeletal coordinates to key
// B) by least median of squares, which wrong pairs do not pull as long as fewer than half are
// wrong. A least-squares fit to every point is the start only when that finds nothing.
std::optional<std::pair<cv::Point2d, cv::Point2d>> robust_start(const std::vector<BoneCorrespondence>& points) {
  if (points.size() >= 3) {
    std::vector<cv::Point2d> s, q;
    for (const auto& c : points) s.push_back(c.s), q.push_back(c.q);
    const cv::Mat m = cv::estimateAffinePartial2D(s, q, cv::noArray(), cv::LMEDS);
    if (!m.empty()) {  // q = J0 + u d + v perp(d): the matrix is [d.x -d.y J0.x; d.y d.x J0.y]
      const cv::Point2d j0(m.at<double>(0, 2), m.at<double>(1, 2)), d(m.at<double>(0, 0), m.at<double>(1, 0));
      if (cv::norm(d) > 0) return std::pair{j0, j0 + d};
    }
  }
  return fit_affine(points);
}

}  // namespace

cv::Point2d skeletal_coordinates(cv::Point2d q, cv::Point2d j0, cv::Point2d j1) {
  const cv::Point2d d = j1 - j0, r = q - j0;
  const double l2 = d.dot(d);
  return {r.dot(d) / l2, r.dot(perp(d)) / l2};
}

cv::Point2d from_skeletal_coordinates(cv::Point2d s, cv::Point2d j0, cv::Point2d j1) {
  const cv::Point2d d = j1 - j0;
  return j0 + s.x * d + s.y * perp(d);
}

std::optional<std::pair<cv::Point2d, cv::Point2d>> fit_bone(const std::vector<BoneCorrespondence>& points,
                                                             const std::optional<std::pair<cv::Point2d, cv::Point2d>>& guess) {
  std::vector<BoneCorrespondence> kept = points;
  auto ends = guess && points.size() >= 2 ? guess : robust_start(kept);
  for (int round = 0; round < kTrimRounds && ends; ++round) {
    std::vector<double> residual;
    for (const auto& c : points) residual.push_back(cv::norm(from_skeletal_coordinates(c.s, ends->first, ends->second) - c.q));
    std::vector<double> sorted = residual;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double limit = std::max(kTrimFloor, kTrimMedians * sorted[sorted.size() / 2]);
    std::vector<BoneCorrespondence> inliers;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (residual[i] <= limit) inliers.push_back(points[i]);
    if (inliers.size() == kept.size() && round > 0) break;
    kept = std::move(inliers);
    if (const auto refit = fit_affine(kept)) ends = refit;
  }
  return ends;
}

Skeleton fit_skeleton(const Skeleton& a, const std::vector<std::vector<BoneCorrespondence>>& attached,
                      const cv::Matx23d& global_motion, const Skeleton* guess) {
  std::vector<cv::Point2d> sum(a.joints.size(), {0, 0});
  std::vector<int> count(a.joints.size(), 0);
  for (std::size_t k = 0; k < a.bones.size(); ++k) {
    std::optional<std::pair<cv::Point2d, cv::Point2d>> start;
    if (guess) {
      const auto& bone = guess->bones[guess->bone_index(a.bones[k].id)];
      start = std::pair{guess->from(bone), guess->to(bone)};
    }
    const auto ends = k < attached.size() ? fit_bone(attached[k], start) : std::nullopt;
    if (!ends) continue;
    sum[a.bones[k].from] += ends->first, ++count[a.bones[k].from];
    sum[a.bones[k].to] += ends->second, ++count[a.bones[k].to];
  }
  Skeleton b = a;
  for (std::size_t j = 0; j < b.joints.size(); ++j) {
    const cv::Point2d p = a.joints[j].position;
    b.joints[j].position = count[j] ? sum[j] / count[j] : cv::Point2d(global_motion * cv::Vec3d(p.x, p.y, 1));
  }
  return b;
}

}  // namespace celkit::tween
