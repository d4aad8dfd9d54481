#include <celkit/pipeline/raster_inbetween.h>

#include <algorithm>
#include <atomic>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <celkit/contour/polygon_raster.h>
#include <celkit/core/error.h>
#include <celkit/core/rgba.h>
#include <celkit/core/stopwatch.h>
#include <celkit/register/texture_warp.h>

namespace celkit::pipeline {
namespace {

// Room around a layer for its motion and for the registration's sliding boundaries: 16 px and a
// tenth of the layer's longer side.
cv::Rect layer_crop(const cv::Mat& mask_a, const cv::Mat& mask_b) {
  const cv::Rect box = cv::boundingRect(mask_a | mask_b);
  const int margin = 16 + std::max(box.width, box.height) / 10;
  const cv::Rect grown(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin);
  return grown & cv::Rect(0, 0, mask_a.cols, mask_a.rows);
}

// The key's pixels of one layer, premultiplied, alpha cut to the layer.
cv::Mat layer_texture(const cv::Mat& premultiplied_key, const cv::Mat& mask, cv::Rect crop) {
  cv::Mat out = premultiplied_key(crop).clone();
  const cv::Mat m = mask(crop);
  for (int y = 0; y < out.rows; ++y) {
    const uchar* inside = m.ptr<uchar>(y);
    cv::Vec4f* p = out.ptr<cv::Vec4f>(y);
    for (int x = 0; x < out.cols; ++x)
      if (!inside[x]) p[x] = {0, 0, 0, 0};
  }
  return out;
}

void check_keys(const cv::Mat& a, const cv::Mat& b, const contour::LayerPartition& la) {
  const auto dims = [](const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); };
  if (a.size() != b.size()) throw InputError("inbetween: the keys differ in size (" + dims(a) + " and " + dims(b) + ")");
  if (a.channels() != b.channels() || a.depth() != b.depth()) {
    throw InputError("inbetween: the keys differ in channels or bit depth (" + std::to_string(a.channels()) + " and " +
                     std::to_string(b.channels()) + " channels)");
  }
  if (la.labels.size() != a.size()) {
    throw InputError("inbetween: the layer images are " + dims(la.labels) + ", the keys " + dims(a));
  }
}

// The Hausdorff distance of the texture a choice used.
double closest(const registration::TextureChoice& c) {
  switch (c.used) {
    case registration::TextureDirection::AToB: return c.hausdorff_ab;
    case registration::TextureDirection::BToA: return c.hausdorff_ba;
    default: return std::min(c.hausdorff_ab, c.hausdorff_ba);
  }
}

}  // namespace

RasterInbetween::RasterInbetween(const cv::Mat& key_a, const cv::Mat& key_b, const contour::LayerPartition& a,
                                 const contour::LayerPartition& b, const RasterInbetweenOptions& options,
                                 const std::map<int, contour::LayerEdits>& edits, const Progress& progress)
    : size_(key_a.size()),
      depth_(key_a.depth()),
      options_(options),
      contours_((check_keys(key_a, key_b, a), a), b, options.contour, edits) {
  const cv::Mat pa = premultiply(straight_rgba(key_a)), pb = premultiply(straight_rgba(key_b));
  const auto& layers = contours_.layers();
  registrations_.resize(layers.size());
  const bool whole = layers.size() > 1;  // with one layer the character's registration is the layer's
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(std::size_t{0}, layers.size() + whole, [&](std::size_t i) {
    const auto start = SteadyClock::now();
    const bool character = i == layers.size();
    LayerRegistration& r = character ? whole_ : registrations_[i];
    r.id = character ? 0 : layers[i].id;
    const cv::Mat ma = character ? a.labels > 0 : contour::layer_mask(a, r.id);
    const cv::Mat mb = character ? b.labels > 0 : contour::layer_mask(b, r.id);
    r.crop = layer_crop(ma, mb);
    r.texture_a = layer_texture(pa, ma, r.crop);
    r.texture_b = layer_texture(pb, mb, r.crop);
    const cv::Mat la = registration::luminance_over_white(r.texture_a);
    const cv::Mat lb = registration::luminance_over_white(r.texture_b);
    r.a_to_b = registration::register_elastic(la, lb, options_.elastic);
    r.b_to_a = registration::register_elastic(lb, la, options_.elastic);
    r.seconds = seconds_since(start);
    if (!character) progress(++done, layers.size());
  });
  if (!whole) return;
  // Each layer's pixels on the character's crop, for the character's registration to carry.
  layer_in_whole_.resize(layers.size());
  tbb::parallel_for(std::size_t{0}, layers.size(), [&](std::size_t i) {
    layer_in_whole_[i] = {layer_texture(pa, contour::layer_mask(a, layers[i].id), whole_.crop),
                          layer_texture(pb, contour::layer_mask(b, layers[i].id), whole_.crop)};
  });
}

registration::TextureChoice RasterInbetween::layer_texture_at(std::size_t i, double t, const cv::Mat& contour,
                                                              cv::Rect roi, bool character) const {
  const LayerRegistration& r = character ? whole_ : registrations_[i];
  const cv::Mat& ta = character ? layer_in_whole_[i].first : r.texture_a;
  const cv::Mat& tb = character ? layer_in_whole_[i].second : r.texture_b;
  const cv::Rect local = roi - r.crop.tl();
  const cv::Mat er1 = registration::warp_texture(ta, registration::intermediate_positions(r.a_to_b, t, local));
  const cv::Mat er2 = registration::warp_texture(tb, registration::intermediate_positions(r.b_to_a, 1 - t, local));
  return registration::choose_texture(er1, er2, contour, t, options_.direction);
}

RasterFrame RasterInbetween::at(double t) const {
  RasterFrame frame;
  frame.t = t;
  frame.contours = contours_.at(t);
  cv::Mat canvas(size_, CV_32FC4, cv::Scalar::all(0));
  cv::Mat coverage(size_, CV_32F, cv::Scalar(0));  // sum of the layers' antialiased silhouettes
  const cv::Rect image(0, 0, size_.width, size_.height);
  for (std::size_t i = 0; i < frame.contours.layers.size(); ++i) {
    const auto& [id, slice] = frame.contours.layers[i];
    const LayerRegistration& r = registrations_[i];
    if (cv::countNonZero(slice.mask) == 0) continue;
    // Everything the contour and both keys' layer cover, in image pixels (the character's
    // registration is evaluated there too: its crop holds the layer's).
    const bool whole = !layer_in_whole_.empty() && options_.direction == registration::TextureDirection::Closer;
    const cv::Rect roi = (cv::boundingRect(slice.mask) | r.crop) & image;
    const cv::Mat contour = slice.mask(roi);
    // Sec. 4.3's rule over the layer's two registrations, and over the character's two when it
    // has more than one layer: the texture whose silhouette is closest to the contour.
    registration::TextureChoice choice = layer_texture_at(i, t, contour, roi, false);
    bool character = false;
    if (whole) {
      registration::TextureChoice other = layer_texture_at(i, t, contour, roi, true);
      if (closest(other) < closest(choice)) choice = std::move(other), character = true;
    }
    const cv::Mat filled = premultiply(registration::fill_contour(choice.texture, contour));
    cv::Mat target = canvas(roi);
    over(filled, target).copyTo(target);
    std::vector<contour::Polygon> local_polygons = slice.polygons;
    for (auto& polygon : local_polygons)
      for (auto& p : polygon) p -= cv::Point2d(roi.tl());
    coverage(roi) += contour::polygon_coverage(local_polygons, roi.size());
    frame.layers.push_back({id, choice.used, character, choice.hausdorff_ab, choice.hausdorff_ba});
  }
  // The layers were clipped to their contours pixel by pixel; the edge of the whole character is
  // antialiased by the contours' coverage (layers meeting along an edge sum to 1 there), with
  // the nearest colour in the pixels only partly covered.
  cv::min(coverage, 1.0, coverage);
  if (cv::countNonZero(coverage) > 0) {
    cv::Mat straight = registration::fill_contour(canvas, coverage > 0);
    cv::insertChannel(coverage, straight, 3);
    canvas = premultiply(straight);
  }
  frame.rgba = unpremultiply(canvas, depth_);
  return frame;
}

}  // namespace celkit::pipeline
