#include <celkit/contour/layer_alignment.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/mask_metrics.h>
#include <celkit/core/nearest_points.h>

namespace celkit::contour {
namespace {

constexpr int kIcpIterations = 50;
constexpr double kIcpTrim = 3.0;
constexpr std::size_t kIcpStride = 3;   // every third contour point of key A is matched
constexpr double kIcpConverged = 1e-4;  // radians plus pixels moved in one step

std::vector<cv::Point2d> positions(const std::vector<Boundary>& boundaries) {
  std::vector<cv::Point2d> points;
  for (const auto& b : boundaries)
    for (const auto& s : b.samples) points.push_back(s.position);
  return points;
}

}  // namespace

cv::Point2d rotate(double angle, cv::Point2d v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

cv::Point2d RigidMotion::at(double t, cv::Point2d p) const {
  return rotate(t * angle, p - pivot) + pivot + t * shift;
}

cv::Point2d RigidMotion::inverse_at(double t, cv::Point2d q) const {
  return rotate(-t * angle, q - pivot - t * shift) + pivot;
}

cv::Matx23d RigidMotion::matrix_at(double t) const {
  const double c = std::cos(t * angle), s = std::sin(t * angle);
  const cv::Point2d offset = pivot + t * shift - rotate(t * angle, pivot);
  return {c, -s, offset.x, s, c, offset.y};
}

cv::Point2d mask_centroid(const cv::Mat& mask) {
  const cv::Moments m = cv::moments(mask != 0, true);
  if (m.m00 <= 0) throw InputError("layer alignment: the layer is empty");
  return {m.m10 / m.m00, m.m01 / m.m00};
}

RigidMotion centroid_alignment(const cv::Mat& mask_a, const cv::Mat& mask_b) {
  RigidMotion motion;
  motion.pivot = mask_centroid(mask_a);
  motion.shift = mask_centroid(mask_b) - motion.pivot;
  return motion;
}

RigidMotion fit_rigid_motion(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b, cv::Point2d pivot) {
  if (a.size() != b.size() || a.size() < 2) {
    throw InputError("rigid fit: needs at least 2 point pairs with as many points in each key");
  }
  cv::Point2d ma(0, 0), mb(0, 0);
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma *= 1.0 / static_cast<double>(a.size()), mb *= 1.0 / static_cast<double>(b.size());
  double dot = 0, cross = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const cv::Point2d p = a[i] - ma, q = b[i] - mb;
    dot += p.x * q.x + p.y * q.y;
    cross += p.x * q.y - p.y * q.x;
  }
  RigidMotion motion;
  motion.pivot = pivot;
  motion.angle = std::atan2(cross, dot);
  motion.shift = mb - rotate(motion.angle, ma - pivot) - pivot;
  return motion;
}

double aligned_overlap(const cv::Mat& mask_a, const cv::Mat& mask_b, const RigidMotion& motion) {
  // Only the region around both keys can overlap: warp key B into a crop around them.
  cv::Rect box = cv::boundingRect(mask_a) | cv::boundingRect(mask_b);
  const int pad = static_cast<int>(std::ceil(cv::norm(motion.shift))) + 2;
  box = cv::Rect(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad) & cv::Rect(0, 0, mask_a.cols, mask_a.rows);
  cv::Matx23d to_b = motion.matrix_at(1.0);
  to_b(0, 2) += to_b(0, 0) * box.x + to_b(0, 1) * box.y;
  to_b(1, 2) += to_b(1, 0) * box.x + to_b(1, 1) * box.y;
  cv::Mat back;
  cv::warpAffine(mask_b != 0, back, cv::Mat(to_b), box.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP,
                 cv::BORDER_CONSTANT, 0);
  return iou(mask_a(box) != 0, back);
}

RigidMotion icp_alignment(const std::vector<Boundary>& a, const std::vector<Boundary>& b, RigidMotion start) {
  std::vector<cv::Point2d> pa;
  const auto all_a = positions(a), pb = positions(b);
  for (std::size_t i = 0; i < all_a.size(); i += kIcpStride) pa.push_back(all_a[i]);
  if (pa.size() < 2 || pb.size() < 2) return start;
  const NearestPoints tree(pb);
  RigidMotion motion = start;
  std::vector<cv::Point2d> moved(pa.size());
  for (int iteration = 0; iteration < kIcpIterations; ++iteration) {
    for (std::size_t i = 0; i < pa.size(); ++i) moved[i] = motion.at(1.0, pa[i]);
    const auto hits = tree.nearest(moved);
    std::vector<double> sorted(hits.size());
    for (std::size_t i = 0; i < hits.size(); ++i) sorted[i] = hits[i].distance;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double limit = kIcpTrim * std::max(sorted[sorted.size() / 2], 1.0);
    std::vector<cv::Point2d> from, to;
    for (std::size_t i = 0; i < pa.size(); ++i) {
      if (hits[i].distance > limit) continue;
      from.push_back(pa[i]);
      to.push_back(pb[hits[i].index]);
    }
    if (from.size() < 2) break;
    const RigidMotion next = fit_rigid_motion(from, to, motion.pivot);
    const double change = std::abs(next.angle - motion.angle) + cv::norm(next.shift - motion.shift);
    motion = next;
    if (change < kIcpConverged) break;
  }
  return motion;
}

}  // namespace celkit::contour
