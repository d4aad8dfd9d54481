#include <celkit/pipeline/layer_preview.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace celkit::pipeline {
namespace {

constexpr int kSubpixelBits = 4;

}  // namespace

cv::Scalar layer_colour(int id) {
  static const cv::Scalar palette[] = {{230, 159, 0}, {86, 180, 233}, {0, 158, 115}, {240, 228, 66},
                                       {0, 114, 178}, {213, 94, 0},   {204, 121, 167}};  // Okabe-Ito
  return palette[static_cast<std::size_t>(std::abs(id) % 7)];
}

cv::Mat colour_labels(const cv::Mat& labels) {
  cv::Mat ids;
  labels.convertTo(ids, CV_32S);
  cv::Mat rgb(labels.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  for (int y = 0; y < ids.rows; ++y) {
    for (int x = 0; x < ids.cols; ++x) {
      const int id = ids.at<int>(y, x);
      if (id == 0) continue;
      const cv::Scalar c = layer_colour(id);
      rgb.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(c[0]), static_cast<uchar>(c[1]), static_cast<uchar>(c[2]));
    }
  }
  return rgb;
}

void draw_polylines(cv::Mat& rgb, const std::vector<std::vector<cv::Point2d>>& lines, cv::Scalar colour, int thickness,
                    bool closed) {
  std::vector<std::vector<cv::Point>> fixed;
  for (const auto& line : lines) {
    std::vector<cv::Point> p;
    for (const auto& q : line) p.emplace_back(cvRound(q.x * (1 << kSubpixelBits)), cvRound(q.y * (1 << kSubpixelBits)));
    fixed.push_back(std::move(p));
  }
  cv::polylines(rgb, fixed, closed, colour, thickness, cv::LINE_AA, kSubpixelBits);
}

}  // namespace celkit::pipeline
