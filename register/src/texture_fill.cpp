#include <celkit/register/texture_fill.h>

#include <vector>

#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/mask_metrics.h>

namespace celkit::registration {
namespace {

cv::Mat solid(const cv::Mat& texture) {
  cv::Mat alpha;
  cv::extractChannel(texture, alpha, 3);
  return alpha >= 0.5f;
}

// The mask with every hole filled: what is not reachable from outside it.
cv::Mat without_holes(const cv::Mat& mask) {
  cv::Mat outside;
  cv::copyMakeBorder(mask, outside, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::floodFill(outside, cv::Point(0, 0), 255);
  return mask | ~outside(cv::Rect(1, 1, mask.cols, mask.rows));
}

}  // namespace

TextureChoice choose_texture(const cv::Mat& er1, const cv::Mat& er2, const cv::Mat& contour, double t,
                             TextureDirection direction, const cv::Mat& in_front) {
  CV_Assert(er1.type() == CV_32FC4 && er2.type() == CV_32FC4 && er1.size() == er2.size() &&
            er1.size() == contour.size() && (in_front.empty() || in_front.size() == contour.size()));
  TextureChoice choice;
  // With the layers in front, the places they hide close up; the slivers left where a hidden
  // place and the layer in front do not meet exactly are holes, filled.
  const auto with_front = [&](const cv::Mat& m) { return in_front.empty() ? m : without_holes(m | in_front); };
  const cv::Mat target = with_front(contour);
  choice.hausdorff_ab = hausdorff_distance(with_front(solid(er1)), target);
  choice.hausdorff_ba = hausdorff_distance(with_front(solid(er2)), target);
  choice.used = direction != TextureDirection::Closer ? direction
                : choice.hausdorff_ba < choice.hausdorff_ab ? TextureDirection::BToA
                                                            : TextureDirection::AToB;
  switch (choice.used) {
    case TextureDirection::BToA: choice.texture = er2; break;
    case TextureDirection::Blend: cv::addWeighted(er1, 1 - t, er2, t, 0, choice.texture); break;
    default: choice.texture = er1;
  }
  return choice;
}

cv::Mat fill_contour(const cv::Mat& texture, const cv::Mat& contour) {
  CV_Assert(texture.type() == CV_32FC4 && texture.size() == contour.size());
  const cv::Mat known = solid(texture);
  if (cv::countNonZero(known) == 0) throw NumericError("texture fill: the warped texture is transparent everywhere");
  // For every pixel, the nearest pixel of known texture (distance transform with labels).
  cv::Mat distance, labels;
  cv::distanceTransform(~known, distance, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  std::vector<cv::Point> seed(cv::countNonZero(known) + 1);
  for (int y = 0; y < known.rows; ++y) {
    const uchar* k = known.ptr<uchar>(y);
    const int* l = labels.ptr<int>(y);
    for (int x = 0; x < known.cols; ++x)
      if (k[x]) seed[l[x]] = {x, y};
  }
  cv::Mat out(texture.size(), CV_32FC4, cv::Scalar::all(0));
  for (int y = 0; y < out.rows; ++y) {
    const uchar* inside = contour.ptr<uchar>(y);
    const int* l = labels.ptr<int>(y);
    cv::Vec4f* o = out.ptr<cv::Vec4f>(y);
    for (int x = 0; x < out.cols; ++x) {
      if (!inside[x]) continue;
      const cv::Point from = seed[l[x]];
      const cv::Vec4f c = texture.at<cv::Vec4f>(from);
      o[x] = {c[0] / c[3], c[1] / c[3], c[2] / c[3], 1.0f};
    }
  }
  return out;
}

}  // namespace celkit::registration
