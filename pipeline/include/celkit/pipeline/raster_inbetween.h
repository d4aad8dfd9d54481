#pragma once
// The whole raster inbetween of a character (de Juan & Bodenheimer Sec. 4): per layer, the
// inbetween contour from contour/ (Sec. 4.1-4.2) and the texture from the elastic registration
// of the layer's two keys in both directions (Sec. 4.3), the closer one clipped to the contour;
// then the layers composited in paint order into one RGBA image.
//
// With more than one layer, the whole character is registered too (both directions), and each
// layer's texture is the closest to its contour by Sec. 4.3's Hausdorff rule among four: its own
// ER1 and ER2 and the character's ER1 and ER2 carrying the layer's pixels. A layer registered
// alone slides freely along its neighbours, which suits large motions; the character's
// registration keeps the texture continuous across layers, which suits small ones.
#include <map>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <celkit/contour/character_inbetween.h>
#include <celkit/core/progress.h>
#include <celkit/register/elastic_registration.h>
#include <celkit/register/texture_fill.h>

namespace celkit::pipeline {

struct RasterInbetweenOptions {
  contour::ContourOptions contour;    // the layers' inbetween contours
  registration::ElasticOptions elastic;  // the texture registration (mu, lambda, pyramid)
  registration::TextureDirection direction = registration::TextureDirection::Closer;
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

  // Layer i's texture at t from its own registrations or the character's, over `roi` (image px).
  registration::TextureChoice layer_texture_at(std::size_t i, double t, const cv::Mat& contour, cv::Rect roi,
                                               bool character) const;
};

}  // namespace celkit::pipeline
