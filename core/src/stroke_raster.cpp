#include <celkit/core/stroke_raster.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include <celkit/core/rgba.h>

#include "segment_box.h"

namespace celkit {
namespace {

constexpr int kShift = 4;  // sub-pixel bits of OpenCV's fixed point
constexpr double kScale = 1 << kShift;

cv::Point fixed(cv::Point2d p) { return {cvRound(p.x * kScale), cvRound(p.y * kScale)}; }

// OpenCV's fills include every pixel their edges touch, which widens a shape by about a pixel:
// the edges are drawn half a pixel inside, so a line of width w covers w pixels across.
constexpr double kEdgeTie = 0.5;

// Antialiasing as a box filter leaves it (each pixel the share of its square the ink covers),
// from the signed distance to the ink's edge: a straight edge at distance d from a pixel's
// centre, with unit normal n, covers the share clamp(1/2 - d / (|n.x| + |n.y|)) of the pixel. The
// ramp is 1 px wide across an edge along the axes and sqrt(2) px across a diagonal one, as the
// square's extent along n is; its mean is exact and its ends are where the square stops touching
// the edge. A band (a line narrower than the ramp) is the difference of its two edges' shares.
constexpr double kRampReach = 0.75;  // px past a stroke's edge that a pixel's square can reach (sqrt(2) / 2)

// One segment as drawn: the convex hull of the discs (a, ra) and (b, rb), round at both ends and
// tapering linearly between them. What does not depend on the pixel is found once.
class DrawnSegment {
 public:
  DrawnSegment(cv::Point2d a, double ra, cv::Point2d b, double rb)
      : a_(a), b_(b), ra_(ra), rb_(rb), length_(cv::norm(b - a)), discs_only_(length_ <= std::abs(ra - rb)) {
    if (discs_only_) return;  // one disc holds the other
    along_ = (b - a) / length_, across_ = {-along_.y, along_.x};
    taper_ = (ra - rb) / length_, cos_taper_ = std::sqrt(1 - taper_ * taper_);
  }

  // The share of the pixel centred at p that the segment covers.
  double coverage(cv::Point2d p) const {
    const Edge e = nearest_edge(p);
    if (e.distance >= kRampReach) return 0;
    const double ramp = std::abs(e.normal.x) + std::abs(e.normal.y);
    const auto share = [ramp](double inside) { return std::clamp(0.5 + inside / ramp, 0.0, 1.0); };
    return share(-e.distance) - share(-e.distance - 2 * e.half_width);
  }

 private:
  struct Edge {
    double distance;     // signed, negative inside
    cv::Point2d normal;  // unit, outward
    double half_width;   // the segment's half-width at the nearest point
  };

  static Edge disc(cv::Point2d from_centre, double radius) {
    const double d = cv::norm(from_centre);
    return {d - radius, d > 0 ? from_centre / d : cv::Point2d(1, 0), radius};
  }

  Edge nearest_edge(cv::Point2d p) const {
    const cv::Point2d pa = p - a_;
    if (discs_only_) {
      const Edge ea = disc(pa, ra_), eb = disc(p - b_, rb_);
      return ea.distance < eb.distance ? ea : eb;
    }
    const double y = pa.dot(along_), signed_x = pa.dot(across_), x = std::abs(signed_x);
    // The discs' common tangents touch them where cos_taper * y - taper * x is 0 and
    // cos_taper * length: before and past those, the nearest point is on a disc.
    const double k = cos_taper_ * y - taper_ * x;
    if (k < 0) return disc(pa, ra_);
    if (k > cos_taper_ * length_) return disc(p - b_, rb_);
    const cv::Point2d normal = (signed_x < 0 ? -cos_taper_ : cos_taper_) * across_ + taper_ * along_;
    return {x * cos_taper_ + y * taper_ - ra_, normal, ra_ + std::clamp(y / length_, 0.0, 1.0) * (rb_ - ra_)};
  }

  cv::Point2d a_, b_;
  double ra_, rb_, length_;
  bool discs_only_;
  cv::Point2d along_, across_;
  double taper_ = 0, cos_taper_ = 1;
};

}  // namespace

cv::Mat render_strokes(const StrokeGraph& graph, cv::Size size) {
  cv::Mat ink(size, CV_8U, cv::Scalar(0));
  for (const auto& s : graph.strokes) {
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const auto& v = s.points[i];
      const double r = std::max(0.0, 0.5 * std::max(1.0, v.thickness) - kEdgeTie);
      cv::circle(ink, fixed(v.position), cvRound(r * kScale), 255, cv::FILLED, cv::LINE_8, kShift);
      if (i == 0) continue;
      const auto& u = s.points[i - 1];
      const cv::Point2d d = v.position - u.position;
      const double length = cv::norm(d);
      if (length <= 0) continue;
      const cv::Point2d n(-d.y / length, d.x / length);
      const double ru = std::max(0.0, 0.5 * std::max(1.0, u.thickness) - kEdgeTie);
      const cv::Point quad[4] = {fixed(u.position + ru * n), fixed(v.position + r * n), fixed(v.position - r * n),
                                 fixed(u.position - ru * n)};
      cv::fillConvexPoly(ink, quad, 4, 255, cv::LINE_8, kShift);
    }
  }
  return ink;
}

cv::Mat render_strokes_antialiased(const StrokeGraph& graph, cv::Size size) {
  cv::Mat coverage(size, CV_8U, cv::Scalar(0));
  const auto draw = [&](const StrokeVertex& u, const StrokeVertex& v) {
    const double ru = 0.5 * std::max(0.0, u.thickness), rv = 0.5 * std::max(0.0, v.thickness);
    const double reach = std::max(ru, rv) + kRampReach;
    const DrawnSegment segment(u.position, ru, v.position, rv);
    const cv::Rect box = segment_box(u.position, v.position, reach, size);
    for (int y = box.y; y < box.y + box.height; ++y) {
      std::uint8_t* row = coverage.ptr<std::uint8_t>(y);
      for (int x = box.x; x < box.x + box.width; ++x) {
        const std::uint8_t c = cv::saturate_cast<std::uint8_t>(255 * segment.coverage({double(x), double(y)}));
        row[x] = std::max(row[x], c);
      }
    }
  };
  for (const auto& s : graph.strokes) {
    if (s.points.size() == 1) draw(s.points[0], s.points[0]);
    for (std::size_t i = 1; i < s.points.size(); ++i) draw(s.points[i - 1], s.points[i]);
  }
  return coverage;
}

cv::Mat render_line_art(const StrokeGraph& graph) {
  cv::Mat coverage;
  render_strokes_antialiased(graph, {graph.width, graph.height}).convertTo(coverage, CV_32F, 1.0 / 255);
  if (graph.appearance.edge_blur_px > 0) cv::GaussianBlur(coverage, coverage, {0, 0}, graph.appearance.edge_blur_px);
  cv::Mat art;
  cv::Mat(1.0 - graph.appearance.darkness * coverage).convertTo(art, CV_8U, 255.0);
  return art;
}

cv::Mat line_art_grey(const cv::Mat& image) {
  const cv::Mat rgba = straight_rgba(image);
  cv::Mat grey(rgba.size(), CV_32F);
  for (int y = 0; y < grey.rows; ++y) {
    const cv::Vec4f* p = rgba.ptr<cv::Vec4f>(y);
    float* g = grey.ptr<float>(y);
    for (int x = 0; x < grey.cols; ++x) g[x] = (p[x][0] + p[x][1] + p[x][2]) / 3 * p[x][3] + 1 - p[x][3];
  }
  return grey;
}

}  // namespace celkit
