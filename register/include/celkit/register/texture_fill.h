#pragma once
// Filling an inbetween contour with texture (de Juan & Bodenheimer Sec. 4.3): of the two
// registrations, ER1 (key A warped towards B) and ER2 (key B warped towards A), the one whose
// silhouette is closer to the inbetween contour C by the Hausdorff distance is used, and its
// texture is clipped to C. Where C reaches beyond the texture (the contour and the texture were
// made by different methods and need not agree to the pixel) the nearest texture colour is used.
//
// Textures are CV_32FC4 RGBA, premultiplied by alpha, values in [0, 1]; masks CV_8U, nonzero =
// inside; all of one size.
#include <opencv2/core/mat.hpp>

namespace celkit::registration {

// Which registration fills the contour: the closer by Hausdorff distance (the paper's rule),
// always ER1, always ER2, or both cross-dissolved at t ((1 - t) ER1 + t ER2).
enum class TextureDirection { Closer, AToB, BToA, Blend };

struct TextureChoice {
  cv::Mat texture;           // the chosen (or blended) texture, premultiplied
  TextureDirection used = TextureDirection::AToB;
  double hausdorff_ab = 0;   // px, ER1's silhouette (alpha >= 1/2) against C
  double hausdorff_ba = 0;   // px, ER2's silhouette against C
};

// `in_front` (optional): what layers painted in front of this one cover at t. Both silhouettes
// and C are taken together with it, so that only real outlines are compared, not the edges of
// the places where a layer in front hides this one (which a layer registered alone keeps where
// its keys had them).
TextureChoice choose_texture(const cv::Mat& er1, const cv::Mat& er2, const cv::Mat& contour, double t,
                             TextureDirection direction = TextureDirection::Closer, const cv::Mat& in_front = {});

// Straight (unassociated) RGBA CV_32FC4: alpha 1 inside `contour`, 0 outside; inside, the
// texture's colour where its alpha is at least 1/2, else the colour of the nearest such pixel.
// Throws NumericError if the texture has no such pixel at all.
cv::Mat fill_contour(const cv::Mat& texture, const cv::Mat& contour);

}  // namespace celkit::registration
