#include <celkit/kort/chain_graph.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace celkit::kort {
namespace {

constexpr int kInclusionSamples = 16;       // points of a tested against b
constexpr double kInsideFraction = 0.9;     // this many of them inside b (or on it) for included(a, b)

constexpr double kMinTeeDegrees = 45;  // a stem meets the bar it ends at at least this steeply
constexpr double kTangentReach = 4;    // px along a chain over which its direction is taken

// Whether chain a's end (side 1) or start (side 0) meets bar's point s as the stem of a T, at a
// clear angle: where a line ends nearly along another, which of the two goes on (which is
// above) is the vectorizer's guess, not the drawing's.
bool clear_tee(const Chain& a, int side, const Chain& bar, double s) {
  const double back = std::min(1.0, kTangentReach / std::max(a.length(), 1e-9));
  const cv::Point2d stem = side ? a.end() - a.at(1 - back) : a.start() - a.at(back);
  const double d = kTangentReach / std::max(bar.length(), 1e-9);
  const double lo = bar.closed ? s - d : std::max(0.0, s - d), hi = bar.closed ? s + d : std::min(1.0, s + d);
  const double angle = angle_between(stem, bar.at(hi) - bar.at(lo));
  return std::min(angle, std::numbers::pi - angle) >= kMinTeeDegrees * std::numbers::pi / 180;
}

constexpr double kMinSpread = 1.0;  // px: a frame thinner than this has no stretch to measure
constexpr double kMaxStretch = 2.0;

// The frame of a set of chains: their length-weighted centroid and spread.
Frame frame_of(const std::vector<const Chain*>& chains) {
  cv::Point2d sum(0, 0);
  double total = 0;
  for (const Chain* c : chains)
    for (std::size_t i = 0; i + 1 < c->points.size(); ++i) {
      const double l = c->arc[i + 1] - c->arc[i];
      sum += 0.5 * l * (c->points[i] + c->points[i + 1]), total += l;
    }
  Frame f;
  if (total <= 0) {
    if (!chains.empty()) f.centre = chains.front()->points.front();
    return f;
  }
  f.centre = sum / total;
  cv::Matx22d cov = cv::Matx22d::zeros();
  for (const Chain* c : chains)
    for (std::size_t i = 0; i + 1 < c->points.size(); ++i) {
      const cv::Point2d d = 0.5 * (c->points[i] + c->points[i + 1]) - f.centre;
      cov += (c->arc[i + 1] - c->arc[i]) / total * cv::Matx22d(d.x * d.x, d.x * d.y, d.x * d.y, d.y * d.y);
    }
  cv::Matx21d values;
  cv::Matx22d vectors;
  cv::eigen(cov, values, vectors);  // rows of `vectors` are the eigenvectors
  if (values(1) < kMinSpread * kMinSpread) return f;
  f.spread = vectors.t() * cv::Matx22d(std::sqrt(values(0)), 0, 0, std::sqrt(values(1))) * vectors;
  return f;
}

double tolerance(const Chain& c, const GroupingOptions& o) {
  const double widest = *std::max_element(c.width.begin(), c.width.end());
  return std::max(o.touch_px, 0.75 * widest);
}

}  // namespace

ChainGraph::ChainGraph(std::vector<Chain> chains, cv::Size canvas, const std::vector<std::vector<int>>& groups,
                       const GroupingOptions& o)
    : chains_(std::move(chains)), canvas_(canvas) {
  const std::size_t n = chains_.size();
  isolated_start_.assign(n, 1), isolated_end_.assign(n, 1);
  ends_at_.assign(n * n, 0), included_.assign(n * n, 0), start_end_inside_.assign(n * n, 0), share_group_.assign(n * n, 0);
  container_.assign(n, -1);
  std::vector<cv::Rect2d> box(n);
  std::vector<std::vector<cv::Point2f>> polygon(n);
  std::vector<double> area(n, 0), tol(n);
  for (std::size_t a = 0; a < n; ++a) {
    const Chain& c = chains_[a];
    std::vector<cv::Point2f> pts(c.points.begin(), c.points.end());
    box[a] = cv::boundingRect(pts);
    tol[a] = tolerance(c, o);
    if (c.closed) polygon[a] = pts, area[a] = std::abs(cv::contourArea(pts));
    if (c.closed) isolated_start_[a] = isolated_end_[a] = 0;
  }
  std::vector<const Chain*> all;
  for (const Chain& c : chains_) all.push_back(&c), frames_.push_back(frame_of({&c}));
  for (const Frame& f : frames_) centroids_.push_back(f.centre);
  drawing_ = frame_of(all);
  if (all.empty()) drawing_.centre = cv::Point2d(canvas.width / 2.0, canvas.height / 2.0);
  for (std::size_t a = 0; a < n; ++a) {
    const Chain& ca = chains_[a];
    for (std::size_t b = 0; b < n; ++b) {
      if (a == b) continue;
      const cv::Rect2d near_b(box[b].x - tol[a], box[b].y - tol[a], box[b].width + 2 * tol[a], box[b].height + 2 * tol[a]);
      if (!ca.closed) {
        for (int side : {0, 1}) {
          const cv::Point2d p = side ? ca.end() : ca.start();
          double s = 0;
          if (!near_b.contains(p) || distance_to_chain(chains_[b], p, &s) > tol[a]) continue;
          (side ? isolated_end_ : isolated_start_)[a] = 0;
          // endsAt is a T-junction: a stops at b's interior; chains meeting end to end are adjacent only.
          const double margin = (tol[a] + 1) / std::max(chains_[b].length(), 1e-9);
          if ((chains_[b].closed || (s > margin && s < 1 - margin)) && clear_tee(ca, side, chains_[b], s)) ends_at_[a * n + b] = 1;
        }
      }
      if (!chains_[b].closed || (ca.closed && area[a] >= area[b])) continue;
      if ((box[a] & near_b).area() <= 0) continue;
      // Only points within b's box can be inside b: most pairs are settled by the boxes alone.
      std::array<cv::Point2d, kInclusionSamples> samples;
      int in_box = 0;
      for (int k = 0; k < kInclusionSamples; ++k) samples[k] = ca.at((k + 0.5) / kInclusionSamples), in_box += near_b.contains(samples[k]);
      int inside = 0;
      for (int k = 0; in_box >= kInsideFraction * kInclusionSamples && k < kInclusionSamples; ++k)
        inside += cv::pointPolygonTest(polygon[b], cv::Point2f(samples[k]), false) >= 0;
      if (inside >= kInsideFraction * kInclusionSamples) {
        included_[a * n + b] = 1;
        if (container_[a] < 0 || area[b] < area[container_[a]]) container_[a] = static_cast<int>(b);
      } else if (!ca.closed) {
        for (const cv::Point2d p : {ca.start(), ca.end()})
          if (near_b.contains(p) && cv::pointPolygonTest(polygon[b], cv::Point2f(p), true) > tol[b]) start_end_inside_[a * n + b] = 1;
      }
    }
  }
  has_groups_ = !groups.empty();
  for (const auto& group : groups)
    for (int a : group)
      for (int b : group)
        if (a != b) share_group_[static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b)] = 1;
}

cv::Matx22d frame_motion(const Frame& a, const Frame& b) {
  if (cv::determinant(a.spread) < kMinSpread * kMinSpread || cv::determinant(b.spread) < kMinSpread * kMinSpread) return cv::Matx22d::eye();
  const cv::Matx22d m = b.spread * a.spread.inv();
  cv::Mat w, u, vt;
  cv::SVD::compute(cv::Mat(m), w, u, vt);
  for (int k = 0; k < 2; ++k) w.at<double>(k) = std::clamp(w.at<double>(k), 1 / kMaxStretch, kMaxStretch);
  return cv::Matx22d(cv::Mat(u * cv::Mat::diag(w) * vt));
}

}  // namespace celkit::kort
