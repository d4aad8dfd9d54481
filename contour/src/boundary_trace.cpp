#include <celkit/contour/boundary_trace.h>

#include <cmath>
#include <unordered_set>

#include <opencv2/imgproc.hpp>

namespace celkit::contour {
namespace {

constexpr int kTangentReach = 3;  // the tangent at i is the chord from i-3 to i+3

cv::Point2d unit(cv::Point2d v) {
  const double n = std::hypot(v.x, v.y);
  return n > 1e-12 ? v * (1.0 / n) : cv::Point2d(0, 0);
}

// Normals of a closed pixel chain: the chord tangent turned a quarter, flipped so that most
// normals point out of the shape. At a one-pixel spike's tip the chord vanishes; there the
// normal points from the mean of the neighbours to the tip.
std::vector<cv::Point2d> chain_normals(const std::vector<cv::Point>& chain, const cv::Mat& mask) {
  const int n = static_cast<int>(chain.size());
  std::vector<cv::Point2d> normals(static_cast<std::size_t>(n));
  const int reach = std::min(kTangentReach, std::max(1, (n - 1) / 2));
  for (int i = 0; i < n; ++i) {
    const cv::Point2d before = chain[static_cast<std::size_t>((i - reach + n) % n)];
    const cv::Point2d after = chain[static_cast<std::size_t>((i + reach) % n)];
    const cv::Point2d tangent = unit(after - before);
    if (tangent != cv::Point2d(0, 0)) {
      normals[static_cast<std::size_t>(i)] = {tangent.y, -tangent.x};
    } else {
      normals[static_cast<std::size_t>(i)] = unit(cv::Point2d(chain[static_cast<std::size_t>(i)]) - 0.5 * (before + after));
    }
  }
  int agree = 0;
  for (int i = 0; i < n; ++i) {
    const cv::Point2d p = chain[static_cast<std::size_t>(i)];
    agree += inside_mask(mask, p + 1.5 * normals[static_cast<std::size_t>(i)]) ? -1 : 1;
  }
  if (agree < 0) {
    for (auto& v : normals) v = -v;
  }
  return normals;
}

double signed_area(const std::vector<cv::Point>& chain) {
  double a = 0;
  for (std::size_t i = 0, j = chain.size() - 1; i < chain.size(); j = i++) {
    a += static_cast<double>(chain[j].x) * chain[i].y - static_cast<double>(chain[i].x) * chain[j].y;
  }
  return 0.5 * a;
}

}  // namespace

bool inside_mask(const cv::Mat& mask, cv::Point2d p) {
  const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
  return x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<uchar>(y, x) != 0;
}

std::vector<Boundary> trace_boundaries(const cv::Mat& mask) {
  cv::Mat binary = mask != 0;
  // Drop specks: components below the minimum area.
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  for (int k = 1; k < count; ++k) {
    if (stats.at<int>(k, cv::CC_STAT_AREA) < kMinComponentArea) binary.setTo(0, labels == k);
  }
  std::vector<std::vector<cv::Point>> chains;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(binary, chains, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  std::vector<Boundary> boundaries;
  std::unordered_set<long long> seen;  // cracks already sampled, at doubled coordinates
  for (std::size_t c = 0; c < chains.size(); ++c) {
    auto& chain = chains[c];
    if (chain.size() < 3) continue;
    Boundary boundary;
    boundary.hole = hierarchy[c][3] >= 0;
    // Clockwise on screen means positive shoelace area with y pointing down; holes run the other way.
    const bool clockwise = signed_area(chain) > 0;
    if (clockwise == boundary.hole) std::reverse(chain.begin(), chain.end());
    const auto normals = chain_normals(chain, binary);
    // The edge itself is the crack between an inside pixel and an outside 4-neighbour: one
    // sample at the middle of each crack the pixel faces (so a thin wall's two sides go to the
    // contour on their own side), each crack once.
    for (std::size_t i = 0; i < chain.size(); ++i) {
      const cv::Point p = chain[i];
      for (const cv::Point step : {cv::Point(1, 0), cv::Point(0, 1), cv::Point(-1, 0), cv::Point(0, -1)}) {
        const cv::Point q = p + step;
        const bool outside = q.x < 0 || q.y < 0 || q.x >= binary.cols || q.y >= binary.rows || !binary.at<uchar>(q);
        if (!outside || normals[i].x * step.x + normals[i].y * step.y < 0) continue;
        if (!seen.insert((static_cast<long long>(2 * p.y + step.y) << 32) | static_cast<unsigned>(2 * p.x + step.x)).second) continue;
        boundary.samples.push_back({cv::Point2d(p) + 0.5 * cv::Point2d(step), normals[i]});
      }
    }
    boundaries.push_back(std::move(boundary));
  }
  return boundaries;
}

}  // namespace celkit::contour
