#pragma once
// Pictures for people: the overlays and contact sheets celkit writes beside its real outputs.
// All functions take celkit images (file channel order, any depth) and return 8-bit RGB.
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace celkit::pipeline {

// Any celkit image as 8-bit RGB (alpha composited over mid grey).
cv::Mat to_display(const cv::Mat& image);

// The frame with the outside of `mask` darkened and the mask's outline drawn in green.
cv::Mat mask_overlay(const cv::Mat& frame, const cv::Mat& mask);

// An RGBA image over a grey checkerboard, so transparency shows.
cv::Mat over_checkerboard(const cv::Mat& rgba);

// An RGBA image over an 8-bit RGB backdrop of its size.
cv::Mat over_backdrop(const cv::Mat& rgba, const cv::Mat& backdrop);

// One tile of a sheet: images shown side by side at a common height, a caption below;
// `highlight` draws a red frame around the tile (e.g. a frame that wants touch-up).
struct SheetTile {
  std::vector<cv::Mat> images;
  std::string caption;
  bool highlight = false;
};

// Tiles in rows of `columns` (fewer if there are fewer tiles), each image scaled to `image_height`
// pixels high.
cv::Mat contact_sheet(const std::vector<SheetTile>& tiles, int columns = 6, int image_height = 360);

}  // namespace celkit::pipeline
