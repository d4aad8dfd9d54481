#pragma once
// The whole raster inbetween of a character (de Juan & Bodenheimer Sec. 4): per layer, the
// inbetween contour from contour/ (Sec. 4.1-4.2) and the texture from the elastic registration
// of the layer's two keys in both directions (Sec. 4.3), the closer one clipped to the contour;
// then the layers composited in paint order into one RGBA image.
//
// With more than one layer, the whole character is registered too (both directions), and each
// layer's texture comes from its own registrations or the character's (carrying the layer's
// pixels), whichever is closer to its contour by Sec. 4.3's Hausdorff rule; within them, the
// direction option's (ER1, ER2, the closer of the two, or both blended). A layer's own
// registration counts only what both keys show of it: where a layer in front hides it, its
// pixels pull nothing. A layer registered
// alone slides freely along its neighbours, which suits large motions; the character's
// registration keeps the texture continuous across layers, which suits small ones.
//
// Layers meet where the keys' layers met: a gap that opens between two layers' contours (a back
// layer's edge was an occlusion, not an outline) is filled from the character's registration.
// The composite's outline is the contours' coverage made as soft as the keys' own edges
// (contour/edge_softness.h), never crisper than the exact coverage. What the keys hold outside
// every layer (a drop shadow, a glow) is carried by the character's registration, both keys
// blended at t, and laid under the layers. Last, where the keys are the same image, or moved by
// under a pixel by the character's registration and their own 3 x 3 ranges, and the inbetween
// shows only that, the keys' cross-dissolve is kept (register/still_pixels.h).
#include <map>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <celkit/contour/character_inbetween.h>
#include <celkit/core/progress.h>
#include <celkit/register/elastic_registration.h>
#include <celkit/register/still_pixels.h>
#include <celkit/register/texture_fill.h>

namespace celkit::pipeline {

struct RasterInbetweenOptions {
  contour::ContourOptions contour;    // the layers' inbetween contours
  registration::ElasticOptions elastic;  // the texture registration (mu, lambda, pyramid)
  // Blend (both registrations, weighted by t as a cross-dissolve) by default: on the kid 0/60 -> 30
  // it scores 22.73 dB against 22.46 with Sec. 4.3's pick of one (Closer), and the kid's repairs
  // 21.79/23.49/23.38 against 21.68/23.44/23.26; Sita's rigid turn 27.26 against 27.68 (DIS 15.2;
  // both before the still pixels and the fringe).
  registration::TextureDirection direction = registration::TextureDirection::Blend;
  bool keep_still = true;  // keep the keys where nothing moved (register/still_pixels.h)
};

// One layer's two registrations, on a crop around both keys' layer.
struct LayerRegistration {
  int id = 0;
  cv::Rect crop;                          // image pixels
  registration::Registration a_to_b;      // ER1: key A onto key B
  registration::Registration b_to_a;      // ER2: key B onto key A
  cv::Mat texture_a, texture_b;           // the crops of each key's layer, premultiplied CV_32FC4
  double seconds = 0;                     // both registrations
};

struct LayerTextureUse {
  int id = 0;
  registration::TextureDirection used = registration::TextureDirection::AToB;
  bool whole_character = false;               // the character's registration, not the layer's
  double hausdorff_ab = 0, hausdorff_ba = 0;  // px
};

struct RasterFrame {
  double t = 0;
  cv::Mat rgba;                      // straight RGBA at the keys' depth
  contour::CharacterFrame contours;  // the layers' inbetween contours and labels
  std::vector<LayerTextureUse> layers;  // back to front
};

class RasterInbetween {
 public:
  // Keys: celkit images of one size, channel count and depth (grey or RGB, with or without
  // alpha); partitions of the same size. Throws InputError for a mismatch or a layer in one
  // key only, NumericError if a fit or a registration fails.
  RasterInbetween(const cv::Mat& key_a, const cv::Mat& key_b, const contour::LayerPartition& a,
                  const contour::LayerPartition& b, const RasterInbetweenOptions& options = {},
                  const std::map<int, contour::LayerEdits>& edits = {}, const Progress& progress = {});

  // The inbetween at t in [0, 1].
  RasterFrame at(double t) const;

  const contour::CharacterInbetween& contours() const { return contours_; }
  const std::vector<LayerRegistration>& registrations() const { return registrations_; }  // back to front
  // The whole character's registration (id 0); empty crops with a single layer.
  const LayerRegistration& character_registration() const { return whole_; }

 private:
  cv::Size size_;
  int depth_ = CV_8U;
  RasterInbetweenOptions options_;
  contour::CharacterInbetween contours_;
  std::vector<LayerRegistration> registrations_;
  LayerRegistration whole_;
  std::vector<std::pair<cv::Mat, cv::Mat>> layer_in_whole_;  // per layer, its pixels of each key on whole_.crop
  double key_softness_ = 0;  // the mean of the keys' edge softness, px
  registration::StillPixels still_;  // empty unless options_.keep_still
  std::pair<cv::Mat, cv::Mat> fringe_;  // each key's pixels outside its layers, on the character's crop; empty if none

  // Pixels between two layers that their contours do not cover whole, where the character's
  // registration carries texture to, filled with it (canvas premultiplied, coverage summed over
  // layers). `moved`: where the character's crop reads each key at t.
  void fill_seams(const contour::CharacterFrame& contours, double t, const std::pair<cv::Mat, cv::Mat>& moved,
                  cv::Mat& canvas, cv::Mat& coverage) const;

  // The character's registration: its own with more than one layer, else the one layer's.
  const LayerRegistration& character() const { return registrations_.size() > 1 ? whole_ : registrations_.front(); }

  // The keys' fringe carried to t, laid under the premultiplied canvas.
  void lay_fringe_under(double t, const std::pair<cv::Mat, cv::Mat>& moved, cv::Mat& canvas) const;

  // Layer i's texture at t from its own registrations or the character's, over `roi` (image px);
  // `in_front` is what the layers in front of it cover at t (registration::choose_texture).
  registration::TextureChoice layer_texture_at(std::size_t i, double t, const cv::Mat& contour, const cv::Mat& in_front,
                                               cv::Rect roi, bool character) const;
};

}  // namespace celkit::pipeline
