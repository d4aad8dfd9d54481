#include <celkit/core/key_ink.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <celkit/core/error.h>
#include <celkit/core/stroke_raster.h>

#include "segment_box.h"

namespace celkit {
namespace {

// A key's grey at p: the nearest pixel's, white past the image.
float grey_at(const cv::Mat& grey, cv::Point2d p) {
  const int x = cvRound(p.x), y = cvRound(p.y);
  return x < 0 || y < 0 || x >= grey.cols || y >= grey.rows ? 1.0f : grey.at<float>(y, x);
}

// One segment's frame: its start, unit direction and normal (any unit pair for a point), length.
struct SegmentFrame {
  cv::Point2d start, along, across;
  double length = 0;

  SegmentFrame(cv::Point2d a, cv::Point2d b) : start(a), length(cv::norm(b - a)) {
    along = length > 1e-9 ? (b - a) / length : cv::Point2d(1, 0);
    across = {-along.y, along.x};
  }
};

// One key's ink for a stroke: its grey, the stroke's vertices in it, its weight in the blend.
struct KeyInk {
  const cv::Mat* grey = nullptr;
  const std::vector<StrokeVertex>* vertices = nullptr;
  float weight = 0;
};

// The same segment in one key: its frame and its widths at the two ends.
struct KeySegment {
  SegmentFrame frame;
  double width_from, width_to;

  KeySegment(const KeyInk& k, std::size_t i)
      : frame((*k.vertices)[i].position, (*k.vertices)[i + 1].position),
        width_from((*k.vertices)[i].thickness), width_to((*k.vertices)[i + 1].thickness) {}

  // Where an offset (along, across) from the point at u of the inbetween's segment, whose line
  // is `width` wide there, lies in the key: the part inside the line scaled to the key's width,
  // the part past its edge kept as it is.
  cv::Point2d point(double u, cv::Point2d offset, double width) const {
    const double key_width = (1 - u) * width_from + u * width_to, d = std::sqrt(offset.dot(offset));
    const double half = 0.5 * width, mapped = d <= half ? (half > 0 ? d * key_width / width : 0) : 0.5 * key_width + d - half;
    const cv::Point2d dir = d > 0 ? offset / d : cv::Point2d(0, 0);
    return frame.start + u * frame.length * frame.along + mapped * (dir.x * frame.along + dir.y * frame.across);
  }
};

// A pixel of a stroke's band: where it is, how far from the stroke, where it lies in each key.
struct BandPixel {
  int x, y;
  float distance;
  cv::Point2d in_key[2];
};

// The pixels of the stroke's band, each with its place in the `keys` given (KeySegment::point).
std::vector<BandPixel> band_of(const Stroke& s, const std::vector<KeyInk>& keys, cv::Size size) {
  std::vector<BandPixel> band;
  std::vector<KeySegment> in_keys;
  for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
    in_keys.clear();
    for (const KeyInk& key : keys) in_keys.emplace_back(key, i);
    const StrokeVertex &p = s.points[i], &q = s.points[i + 1];
    const SegmentFrame f(p.position, q.position);
    const double reach = 0.5 * std::max(p.thickness, q.thickness) + kKeyInkHaloPx;
    const cv::Rect box = segment_box(p.position, q.position, reach, size);
    for (int y = box.y; y < box.br().y; ++y) {
      for (int x = box.x; x < box.br().x; ++x) {
        const cv::Point2d v = cv::Point2d(x, y) - f.start;
        const double u = f.length > 1e-9 ? std::clamp(v.dot(f.along) / f.length, 0.0, 1.0) : 0.0;
        const cv::Point2d offset = v - u * f.length * f.along;
        const double width = (1 - u) * p.thickness + u * q.thickness;
        const double d = std::sqrt(offset.dot(offset));
        if (d > 0.5 * width + kKeyInkHaloPx) continue;
        const cv::Point2d local(offset.dot(f.along), offset.dot(f.across));
        BandPixel b{x, y, static_cast<float>(d), {}};
        for (std::size_t k = 0; k < in_keys.size(); ++k) b.in_key[k] = in_keys[k].point(u, local, width);
        band.push_back(b);
      }
    }
  }
  return band;
}

// The shift between the two keys' ink along the band that makes their greys agree best (least
// squares): the best whole-pixel shift within kMaxRegistrationPx, then the best half-pixel step
// about it; no shift unless one does better.
cv::Point2d registration(const std::vector<BandPixel>& band, const std::vector<KeyInk>& keys, double t) {
  const auto cost = [&](cv::Point2d delta) {
    double sum = 0;
    for (const BandPixel& b : band) {
      const float d = grey_at(*keys[0].grey, b.in_key[0] + t * delta) - grey_at(*keys[1].grey, b.in_key[1] - (1 - t) * delta);
      sum += d * d;
    }
    return sum;
  };
  cv::Point2d best(0, 0);
  double lowest = cost(best);
  const auto search = [&](cv::Point2d centre, double step, int steps) {
    for (int j = -steps; j <= steps; ++j)
      for (int i = -steps; i <= steps; ++i) {
        if (!i && !j) continue;
        const cv::Point2d delta = centre + step * cv::Point2d(i, j);
        if (const double c = cost(delta); c < lowest - 1e-9) lowest = c, best = delta;
      }
  };
  search({0, 0}, 1.0, kMaxRegistrationPx);
  search(best, 0.5, 1);
  return best;
}

// How much the two keys' greys differ along a band, over the ink they hold there: 0 where they
// agree, 1 where their ink never overlaps. `at(b, k)` is band pixel b's place in key k.
template <typename Place>
double disagreement(const std::vector<BandPixel>& band, const cv::Mat& a, const cv::Mat& b, Place at) {
  double diff = 0, ink = 0;
  for (const BandPixel& p : band) {
    const float ga = grey_at(a, at(p, 0)), gb = grey_at(b, at(p, 1));
    diff += std::abs(ga - gb), ink += (1 - ga) + (1 - gb);
  }
  return ink > 0 ? diff / ink : 0;
}

cv::Point2d pixel_of(const BandPixel& b) { return {static_cast<double>(b.x), static_cast<double>(b.y)}; }

// `grey_of(b)` drawn at each pixel b of the band where the stroke is nearer than any drawn before.
void draw_pixels(const std::vector<BandPixel>& band, cv::Mat& out, cv::Mat& nearest, auto grey_of) {
  for (const BandPixel& b : band) {
    float& best = nearest.at<float>(b.y, b.x);
    if (b.distance >= best) continue;
    out.at<float>(b.y, b.x) = grey_of(b), best = b.distance;
  }
}

// The stroke's band drawn into `out` (CV_32F grey) with ink from its keys, where the stroke is
// nearer than any drawn before (`nearest`, CV_32F px).
void draw_band(const Stroke& s, const std::vector<KeyInk>& keys, double t, cv::Mat& out, cv::Mat& nearest) {
  const std::vector<BandPixel> band = band_of(s, keys, out.size());
  if (keys.size() == 1) {
    draw_pixels(band, out, nearest, [&](const BandPixel& b) { return grey_at(*keys[0].grey, b.in_key[0]); });
    return;
  }
  const cv::Point2d delta = registration(band, keys, t);
  const cv::Point2d shift[2] = {t * delta, -(1 - t) * delta};
  const cv::Mat &a = *keys[0].grey, &b = *keys[1].grey;
  const double moved = disagreement(band, a, b, [&](const BandPixel& p, int k) { return p.in_key[k] + shift[k]; });
  // The stroke where each key drew it, and the two keys compared there, pixel for pixel (so its
  // band needs no place in either key).
  std::vector<BandPixel> in_place[2];
  double still = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    Stroke own = s;
    own.points = *keys[k].vertices;
    in_place[k] = band_of(own, {}, out.size());
    still += 0.5 * disagreement(in_place[k], a, b, [](const BandPixel& p, int) { return pixel_of(p); });
  }
  if (still < moved) {
    // The keys agree better where they lie than along the correspondence: the stroke hardly moves
    // and its match is wrong. Where either key drew it, the keys are dissolved by t.
    const auto dissolved = [&](const BandPixel& p) {
      return keys[0].weight * grey_at(a, pixel_of(p)) + keys[1].weight * grey_at(b, pixel_of(p));
    };
    for (const auto& own : in_place) draw_pixels(own, out, nearest, dissolved);
    return;
  }
  draw_pixels(band, out, nearest, [&](const BandPixel& p) {
    return keys[0].weight * grey_at(a, p.in_key[0] + shift[0]) + keys[1].weight * grey_at(b, p.in_key[1] + shift[1]);
  });
}

cv::Mat key_grey(const cv::Mat& key, const StrokeGraph& graph, const char* which) {
  if (key.cols != graph.width || key.rows != graph.height) {
    throw InputError(std::string("key ink: key ") + which + " is " + std::to_string(key.cols) + "x" + std::to_string(key.rows) +
                     ", the inbetween " + std::to_string(graph.width) + "x" + std::to_string(graph.height));
  }
  return line_art_grey(key);
}

}  // namespace

cv::Mat draw_with_key_ink(const TracedInbetween& inbetween, const cv::Mat& key_a, const cv::Mat& key_b, double t) {
  const StrokeGraph& g = inbetween.graph;
  if (inbetween.origins.empty()) return render_line_art(g);
  if (inbetween.origins.size() != g.strokes.size()) throw std::invalid_argument("key ink: an origin per stroke is needed");
  const cv::Mat a = key_grey(key_a, g, "A"), b = key_grey(key_b, g, "B");
  cv::Mat out(g.height, g.width, CV_32F, cv::Scalar(1.0f)), nearest(out.size(), CV_32F, cv::Scalar(1e9f));
  for (std::size_t k = 0; k < g.strokes.size(); ++k) {
    const Stroke& s = g.strokes[k];
    const StrokeOrigin& o = inbetween.origins[k];
    for (const auto* in : {&o.in_a, &o.in_b})
      if (!in->empty() && in->size() != s.points.size()) throw std::invalid_argument("key ink: an origin per vertex is needed");
    std::vector<KeyInk> keys;
    const bool both = !o.in_a.empty() && !o.in_b.empty();
    if (!o.in_a.empty()) keys.push_back({&a, &o.in_a, static_cast<float>(both ? 1 - t : 1.0)});
    if (!o.in_b.empty()) keys.push_back({&b, &o.in_b, static_cast<float>(both ? t : 1.0)});
    if (!keys.empty()) draw_band(s, keys, t, out, nearest);
  }
  cv::Mat art;
  out.convertTo(art, CV_8U, 255.0);
  return art;
}

}  // namespace celkit
