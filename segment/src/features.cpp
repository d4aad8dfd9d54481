#include <celkit/segment/features.h>

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/segment/lucas_kanade.h>

namespace celkit::segment {

std::string to_string(FeatureSet features) { return features == FeatureSet::Rgb ? "rgb" : "rgb+flow"; }

FeatureSet parse_feature_set(const std::string& name) {
  if (name == "rgb") return FeatureSet::Rgb;
  if (name == "rgb+flow") return FeatureSet::RgbFlow;
  throw InputError("unknown feature set \"" + name + "\" (expected rgb or rgb+flow)");
}

int feature_count(FeatureSet features) { return features == FeatureSet::Rgb ? 3 : 4; }

cv::Mat to_rgb(const cv::Mat& image) {
  switch (image.channels()) {
    case 3: return image;
    case 4: { cv::Mat rgb; cv::cvtColor(image, rgb, cv::COLOR_RGBA2RGB); return rgb; }
    case 1: { cv::Mat rgb; cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB); return rgb; }
    default: {  // grey + alpha
      cv::Mat grey;
      cv::extractChannel(image, grey, 0);
      cv::Mat rgb;
      cv::cvtColor(grey, rgb, cv::COLOR_GRAY2RGB);
      return rgb;
    }
  }
}

cv::Mat luminance(const cv::Mat& image) {
  cv::Mat rgb = to_rgb(image), unit, grey;
  rgb.convertTo(unit, CV_32F, 1.0 / full_scale(image.depth()));
  cv::cvtColor(unit, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

std::array<double, 3> rgb_feature(const cv::Mat& rgb, int x, int y) {
  std::array<double, 3> f{};
  const double full = full_scale(rgb.depth());
  for (int c = 0; c < 3; ++c) {
    double v = 0;
    switch (rgb.depth()) {
      case CV_8U: v = rgb.ptr<std::uint8_t>(y)[3 * x + c]; break;
      case CV_16U: v = rgb.ptr<std::uint16_t>(y)[3 * x + c]; break;
      default: v = rgb.ptr<float>(y)[3 * x + c]; break;
    }
    f[c] = unit_feature(v, full);
  }
  return f;
}

cv::Mat flow_magnitude(const cv::Mat* previous, const cv::Mat& frame, const cv::Mat* next) {
  if (!previous && !next) throw InputError("the rgb+flow features need a temporally adjacent frame");
  const cv::Mat grey = luminance(frame);
  cv::Mat sum = cv::Mat::zeros(frame.size(), CV_32F);
  int count = 0;
  for (const cv::Mat* neighbour : {previous, next}) {
    if (!neighbour) continue;
    if (neighbour->size() != frame.size()) throw InputError("adjacent frames differ in size");
    const cv::Mat flow = lucas_kanade_flow(grey, luminance(*neighbour));
    cv::Mat channels[2], magnitude;
    cv::split(flow, channels);
    cv::magnitude(channels[0], channels[1], magnitude);
    sum += magnitude;
    ++count;
  }
  return sum / count;
}

}  // namespace celkit::segment
