#include <celkit/register/rigid_prealignment.h>

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace celkit::registration {
namespace {

constexpr int kWorkingSide = 256;  // ECC runs on images no longer than this, px

// The centroid of 1 - luminance; the image centre for a blank image.
cv::Point2d ink_centroid(const cv::Mat& luminance) {
  const cv::Moments m = cv::moments(1.0f - luminance);
  if (m.m00 <= 1e-6) return {(luminance.cols - 1) / 2.0, (luminance.rows - 1) / 2.0};
  return {m.m10 / m.m00, m.m01 / m.m00};
}

double half_ssd_after(const cv::Mat& source, const cv::Mat& destination, const cv::Matx23d& p) {
  cv::Mat warped;
  cv::warpAffine(source, warped, cv::Mat(p), destination.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
  const cv::Mat d = warped - destination;
  return 0.5 * d.dot(d);
}

// A motion found on images pyrDown'ed by `scale` (their pixel centres) at full resolution.
cv::Matx23d at_full_scale(const cv::Matx23d& p, double scale) {
  const double e = (scale - 1) / 2;
  const double tx = scale * p(0, 2) + e - (p(0, 0) + p(0, 1)) * e;
  const double ty = scale * p(1, 2) + e - (p(1, 0) + p(1, 1)) * e;
  return {p(0, 0), p(0, 1), tx, p(1, 0), p(1, 1), ty};
}

}  // namespace

RigidAlignment rigid_prealignment(const cv::Mat& source, const cv::Mat& destination) {
  RigidAlignment out;
  out.pivot = ink_centroid(destination);
  cv::Mat s = source, d = destination;
  double scale = 1;
  while (std::max(s.cols, s.rows) > kWorkingSide) {
    cv::pyrDown(s, s), cv::pyrDown(d, d);
    scale *= 2;
  }
  const cv::Point2d cs = ink_centroid(s), cd = ink_centroid(d);
  std::vector<cv::Matx23d> candidates{{1, 0, 0, 0, 1, 0}, {1, 0, cs.x - cd.x, 0, 1, cs.y - cd.y}};
  for (std::size_t start = 0, n = candidates.size(); start < n; ++start) {
    cv::Mat warp(candidates[start]);
    warp.convertTo(warp, CV_32F);
    try {
      cv::findTransformECC(d, s, warp, cv::MOTION_EUCLIDEAN,
                           cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 60, 1e-5), cv::noArray(), 5);
      const cv::Matx23f p = warp;
      candidates.emplace_back(p(0, 0), p(0, 1), p(0, 2), p(1, 0), p(1, 1), p(1, 2));
    } catch (const cv::Exception&) {
      // ECC did not converge from this start (a flat image, or too far apart): not a candidate.
    }
  }
  // Judged at full resolution: at the working scale thin lines blur into their fills, and a
  // motion that matches the blur can mismatch the lines themselves.
  std::vector<cv::Matx23d> full;
  std::vector<double> costs;
  for (const auto& p : candidates) {
    full.push_back(at_full_scale(p, scale));
    costs.push_back(half_ssd_after(source, destination, full.back()));
  }
  out.destination_to_source = full[std::min_element(costs.begin(), costs.end()) - costs.begin()];
  return out;
}

}  // namespace celkit::registration
