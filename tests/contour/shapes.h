#pragma once
// Synthetic silhouettes for the contour tests.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace celkit::contour::shapes {

inline cv::Mat disc(cv::Size size, cv::Point2d centre, double radius) {
  cv::Mat mask(size, CV_8U, cv::Scalar(0));
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      if (std::hypot(x - centre.x, y - centre.y) < radius) mask.at<uchar>(y, x) = 255;
  return mask;
}

// A blob with a bay, a thin spike and a hole: the features that trouble contour methods.
inline cv::Mat blob(cv::Size size, cv::Point offset = {0, 0}) {
  cv::Mat mask(size, CV_8U, cv::Scalar(0));
  cv::ellipse(mask, cv::Point(60, 60) + offset, cv::Size(40, 28), 15, 0, 360, 255, cv::FILLED);
  cv::circle(mask, cv::Point(95, 40) + offset, 14, 0, cv::FILLED);                 // bay
  cv::line(mask, cv::Point(30, 60) + offset, cv::Point(8, 70) + offset, 255, 2);  // spike
  cv::circle(mask, cv::Point(55, 65) + offset, 6, 0, cv::FILLED);                  // hole
  return mask;
}

}  // namespace celkit::contour::shapes
