#include <celkit/pipeline/preview.h>

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include <celkit/core/image_io.h>

namespace celkit::pipeline {
namespace {

const cv::Scalar kBackdrop(248, 248, 244);
const cv::Scalar kGreen(40, 230, 60);
const cv::Scalar kRed(230, 30, 30);

cv::Mat checkerboard(cv::Size size) {
  cv::Mat board(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      board.at<cv::Vec3b>(y, x) = ((x / 8 + y / 8) % 2) ? cv::Vec3b(200, 200, 200) : cv::Vec3b(150, 150, 150);
  return board;
}

// Straight-alpha composite of unit RGB + alpha over an 8-bit RGB backdrop.
cv::Mat composite(const cv::Mat& unit_rgba, const cv::Mat& backdrop) {
  cv::Mat out(backdrop.size(), CV_8UC3);
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      const cv::Vec4f p = unit_rgba.at<cv::Vec4f>(y, x);
      const cv::Vec3b b = backdrop.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c)
        out.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<std::uint8_t>(255.0f * p[c] * p[3] + b[c] * (1.0f - p[3]));
    }
  return out;
}

cv::Mat unit_rgba(const cv::Mat& image) {
  cv::Mat unit, rgba;
  image.convertTo(unit, CV_32F, 1.0 / full_scale(image.depth()));
  switch (image.channels()) {
    case 1: cv::cvtColor(unit, rgba, cv::COLOR_GRAY2RGBA); break;
    case 2: {
      cv::Mat planes[2];
      cv::split(unit, planes);
      std::vector<cv::Mat> four{planes[0], planes[0], planes[0], planes[1]};
      cv::merge(four, rgba);
      break;
    }
    case 3: cv::cvtColor(unit, rgba, cv::COLOR_RGB2RGBA); break;
    default: rgba = unit; break;
  }
  return rgba;
}

}  // namespace

cv::Mat to_display(const cv::Mat& image) {
  return composite(unit_rgba(image), cv::Mat(image.size(), CV_8UC3, cv::Scalar(128, 128, 128)));
}

cv::Mat mask_overlay(const cv::Mat& frame, const cv::Mat& mask) {
  cv::Mat shown = to_display(frame);
  cv::Mat darker = shown * 0.35;
  darker.copyTo(shown, mask == 0);
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(mask.clone(), outlines, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  const int thickness = std::max(2, frame.cols / 150);  // still visible in a thumbnail
  cv::drawContours(shown, outlines, -1, kGreen, thickness, cv::LINE_8);
  return shown;
}

cv::Mat over_checkerboard(const cv::Mat& rgba) { return composite(unit_rgba(rgba), checkerboard(rgba.size())); }

cv::Mat over_backdrop(const cv::Mat& rgba, const cv::Mat& backdrop) { return composite(unit_rgba(rgba), backdrop); }

cv::Mat contact_sheet(const std::vector<SheetTile>& tiles, int columns, int image_height) {
  constexpr int kGap = 8, kCaption = 22;
  std::vector<cv::Mat> rendered;
  int tile_width = 0;
  for (const SheetTile& tile : tiles) {
    std::vector<cv::Mat> scaled;
    for (const cv::Mat& image : tile.images) {
      cv::Mat s;
      const int w = std::max(1, image.cols * image_height / std::max(1, image.rows));
      cv::resize(image, s, cv::Size(w, image_height), 0, 0, cv::INTER_AREA);
      scaled.push_back(s);
    }
    cv::Mat row;
    cv::hconcat(scaled, row);
    cv::Mat cell(image_height + kCaption, row.cols, CV_8UC3, kBackdrop);
    row.copyTo(cell(cv::Rect(0, 0, row.cols, row.rows)));
    cv::putText(cell, tile.caption, cv::Point(4, image_height + 16), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                tile.highlight ? kRed : cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    if (tile.highlight) cv::rectangle(cell, cv::Rect(0, 0, cell.cols, cell.rows), kRed, 3);
    tile_width = std::max(tile_width, cell.cols);
    rendered.push_back(cell);
  }
  columns = std::max(1, std::min<int>(columns, static_cast<int>(tiles.size())));
  const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  cv::Mat sheet(kGap + rows * (image_height + kCaption + kGap), kGap + columns * (tile_width + kGap), CV_8UC3,
                kBackdrop);
  for (std::size_t i = 0; i < rendered.size(); ++i) {
    const int r = static_cast<int>(i) / columns, c = static_cast<int>(i) % columns;
    rendered[i].copyTo(sheet(cv::Rect(kGap + c * (tile_width + kGap), kGap + r * (image_height + kCaption + kGap),
                                      rendered[i].cols, rendered[i].rows)));
  }
  return sheet;
}

}  // namespace celkit::pipeline
