#include <celkit/pipeline/raster_inbetween.h>

#include <algorithm>
#include <atomic>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <celkit/contour/edge_softness.h>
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

// 1 where the key shows layer i's place, 0 where a layer painted in front of it covers it
// (contours().layers() are back to front), on the crop.
cv::Mat unhidden(const contour::LayerPartition& key, const std::vector<contour::LayerInfo>& layers, std::size_t i,
                 cv::Rect crop) {
  cv::Mat front(crop.size(), CV_8U, cv::Scalar(0));
  for (std::size_t j = i + 1; j < layers.size(); ++j) front |= contour::layer_mask(key, layers[j].id)(crop);
  cv::Mat weight;
  cv::Mat(front == 0).convertTo(weight, CV_32F, 1.0 / 255);
  return weight;
}

// Where the key shows something that no layer holds (a drop shadow, a glow).
cv::Mat outside_layers(const cv::Mat& premultiplied_key, const contour::LayerPartition& key) {
  cv::Mat alpha;
  cv::extractChannel(premultiplied_key, alpha, 3);
  return (alpha > 0) & (key.labels == 0);
}

// 1 where the registration moves the pixel by under registration::kStillMotionPx both ways, 0
// elsewhere and outside its crop.
cv::Mat moved_little(const LayerRegistration& r, cv::Size image) {
  cv::Mat slow(image, CV_8U, cv::Scalar(0));
  const cv::Mat ab = r.a_to_b.source_positions(), ba = r.b_to_a.source_positions();
  for (int y = 0; y < ab.rows; ++y) {
    const cv::Point2f *p = ab.ptr<cv::Point2f>(y), *q = ba.ptr<cv::Point2f>(y);
    uchar* s = slow.ptr<uchar>(y + r.crop.y) + r.crop.x;
    for (int x = 0; x < ab.cols; ++x) {
      const cv::Point2f here(static_cast<float>(x), static_cast<float>(y));
      s[x] = std::max(cv::norm(p[x] - here), cv::norm(q[x] - here)) < registration::kStillMotionPx;
    }
  }
  return slow;
}

double alpha_softness(const cv::Mat& premultiplied) {
  cv::Mat alpha;
  cv::extractChannel(premultiplied, alpha, 3);
  return contour::edge_softness(alpha);
}

// The Hausdorff distance of the texture a choice used.
double closest(const registration::TextureChoice& c) {
  switch (c.used) {
    case registration::TextureDirection::AToB: return c.hausdorff_ab;
    case registration::TextureDirection::BToA: return c.hausdorff_ba;
    default: return std::min(c.hausdorff_ab, c.hausdorff_ba);
  }
}

// A gap between layers is at most twice this wide.
constexpr int kSeamReachPx = 3;

// Pixels within kSeamReachPx of two layers or more.
cv::Mat between_layers(const contour::CharacterFrame& contours) {
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * kSeamReachPx + 1, 2 * kSeamReachPx + 1});
  cv::Mat count(contours.labels.size(), CV_8U, cv::Scalar(0)), near;
  for (const auto& layer : contours.layers) {
    cv::dilate(layer.second.mask, near, disc);
    cv::add(count, 1, count, near);
  }
  return count >= 2;
}

// Where each pixel of `local` (pixels of the registration's crop) reads key A and key B at t,
// along a registration's two fields (ER1, ER2).
std::pair<cv::Mat, cv::Mat> positions_at(const LayerRegistration& r, double t, cv::Rect local) {
  using registration::intermediate_positions;
  return {intermediate_positions(r.a_to_b, t, local), intermediate_positions(r.b_to_a, 1 - t, local)};
}

// Textures of both keys carried to t, read at positions_at's.
std::pair<cv::Mat, cv::Mat> carried_to(const cv::Mat& ta, const cv::Mat& tb, const std::pair<cv::Mat, cv::Mat>& at) {
  return {registration::warp_texture(ta, at.first), registration::warp_texture(tb, at.second)};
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
  key_softness_ = 0.5 * (alpha_softness(pa) + alpha_softness(pb));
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
    // A layer's registration counts only what both keys show of it: the places a layer in front
    // covers pull nothing (the character's registration has nothing in front).
    const bool hidden = !character && i + 1 < layers.size();
    const cv::Mat wa = hidden ? unhidden(a, layers, i, r.crop) : cv::Mat();
    const cv::Mat wb = hidden ? unhidden(b, layers, i, r.crop) : cv::Mat();
    r.a_to_b = registration::register_elastic(la, lb, options_.elastic, wa, wb);
    r.b_to_a = registration::register_elastic(lb, la, options_.elastic, wb, wa);
    r.seconds = seconds_since(start);
    if (!character) progress(++done, layers.size());
  });
  if (options_.keep_still) still_ = registration::still_pixels(pa, pb, moved_little(character(), size_));
  const cv::Mat fringe_a = outside_layers(pa, a), fringe_b = outside_layers(pb, b);
  if (cv::countNonZero(fringe_a) + cv::countNonZero(fringe_b) > 0)
    fringe_ = {layer_texture(pa, fringe_a, character().crop), layer_texture(pb, fringe_b, character().crop)};
  if (!whole) return;
  // Each layer's pixels on the character's crop, for the character's registration to carry.
  layer_in_whole_.resize(layers.size());
  tbb::parallel_for(std::size_t{0}, layers.size(), [&](std::size_t i) {
    layer_in_whole_[i] = {layer_texture(pa, contour::layer_mask(a, layers[i].id), whole_.crop),
                          layer_texture(pb, contour::layer_mask(b, layers[i].id), whole_.crop)};
  });
}

registration::TextureChoice RasterInbetween::layer_texture_at(std::size_t i, double t, const cv::Mat& contour,
                                                              const cv::Mat& in_front, cv::Rect roi,
                                                              bool character) const {
  const LayerRegistration& r = character ? whole_ : registrations_[i];
  const cv::Mat& ta = character ? layer_in_whole_[i].first : r.texture_a;
  const cv::Mat& tb = character ? layer_in_whole_[i].second : r.texture_b;
  const auto [er1, er2] = carried_to(ta, tb, positions_at(r, t, roi - r.crop.tl()));
  return registration::choose_texture(er1, er2, contour, t, options_.direction, in_front);
}

void RasterInbetween::fill_seams(const contour::CharacterFrame& contours, double t,
                                 const std::pair<cv::Mat, cv::Mat>& moved, cv::Mat& canvas, cv::Mat& coverage) const {
  if (layer_in_whole_.empty()) return;
  const cv::Rect roi = whole_.crop;
  cv::Mat seam = between_layers(contours)(roi) & (coverage(roi) < 1.0f);
  if (cv::countNonZero(seam) == 0) return;
  cv::Mat inside(roi.size(), CV_8U, cv::Scalar(0));
  for (const auto& layer : contours.layers) inside |= layer.second.mask(roi);
  const auto [er1, er2] = carried_to(whole_.texture_a, whole_.texture_b, moved);
  const cv::Mat texture = registration::choose_texture(er1, er2, inside, t, options_.direction).texture;
  cv::Mat alpha;
  cv::extractChannel(texture, alpha, 3);
  seam &= alpha >= 0.5f;
  cv::Mat target = canvas(roi), cover = coverage(roi);
  for (int y = 0; y < roi.height; ++y) {
    const uchar* s = seam.ptr<uchar>(y);
    const cv::Vec4f* c = texture.ptr<cv::Vec4f>(y);
    cv::Vec4f* o = target.ptr<cv::Vec4f>(y);
    float* k = cover.ptr<float>(y);
    for (int x = 0; x < roi.width; ++x) {
      if (!s[x]) continue;
      if (o[x][3] < 0.5f) o[x] = c[x] * (1.0f / c[x][3]);  // no layer's pixel: the character's texture
      k[x] = 1;
    }
  }
}

void RasterInbetween::lay_fringe_under(double t, const std::pair<cv::Mat, cv::Mat>& moved, cv::Mat& canvas) const {
  if (fringe_.first.empty()) return;
  const auto [from_a, from_b] = carried_to(fringe_.first, fringe_.second, moved);
  cv::Mat fringe;
  cv::addWeighted(from_a, 1 - t, from_b, t, 0, fringe);
  cv::Mat target = canvas(character().crop);
  over(target, fringe).copyTo(target);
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
    const bool whole = !layer_in_whole_.empty();
    const cv::Rect roi = (cv::boundingRect(slice.mask) | r.crop) & image;
    const cv::Mat contour = slice.mask(roi);
    // Sec. 4.3's rule over the layer's two registrations, and over the character's two when it
    // has more than one layer: the texture whose silhouette is closest to the contour.
    cv::Mat in_front;  // none for the front layer
    for (std::size_t j = i + 1; j < frame.contours.layers.size(); ++j)
      in_front = in_front.empty() ? frame.contours.layers[j].second.mask(roi).clone()
                                  : cv::Mat(in_front | frame.contours.layers[j].second.mask(roi));
    registration::TextureChoice choice = layer_texture_at(i, t, contour, in_front, roi, false);
    bool character = false;
    if (whole) {
      registration::TextureChoice other = layer_texture_at(i, t, contour, in_front, roi, true);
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
  // the nearest colour in the pixels only partly covered, and softened to the keys' edge.
  cv::min(coverage, 1.0, coverage);
  // The character's fields at t over its crop, which the seams and the fringe share.
  const bool carries = !layer_in_whole_.empty() || !fringe_.first.empty();
  const auto moved = carries ? positions_at(character(), t, {{0, 0}, character().crop.size()}) : std::pair<cv::Mat, cv::Mat>{};
  fill_seams(frame.contours, t, moved, canvas, coverage);
  coverage = contour::soften_edge(coverage, key_softness_);
  if (cv::countNonZero(coverage) > 0) {
    cv::Mat straight = registration::fill_contour(canvas, coverage > 0);
    cv::insertChannel(coverage, straight, 3);
    canvas = premultiply(straight);
  }
  lay_fringe_under(t, moved, canvas);
  if (options_.keep_still) registration::keep_still_pixels(still_, t, canvas);
  frame.rgba = unpremultiply(canvas, depth_);
  return frame;
}

}  // namespace celkit::pipeline
