#include <celkit/segment/morphology.h>

#include <vector>

#include <opencv2/imgproc.hpp>

namespace celkit::segment {

double min_region_area(const MorphologyOptions& options, double area) {
  return options.min_area >= 0 ? options.min_area : kDefaultMinAreaFraction * area;
}

cv::Mat keep_regions(const cv::Mat& mask, const MorphologyOptions& options, MorphologyReport* report) {
  CV_Assert(mask.type() == CV_8UC1);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (int i = 1; i < n; ++i)
    if (largest == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) largest = i;
  const double threshold = min_region_area(options, static_cast<double>(mask.total()));
  std::vector<std::uint8_t> keep(n, 0);
  MorphologyReport local;
  local.regions = n - 1;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    keep[i] = i == largest || (!options.largest_only && area >= threshold);
    if (!keep[i]) {
      ++local.regions_removed;
      local.removed_area += area;
      local.largest_removed_area = std::max<long>(local.largest_removed_area, area);
    }
  }
  cv::Mat out(mask.size(), CV_8U);
  for (int y = 0; y < mask.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < mask.cols; ++x) o[x] = keep[l[x]] ? 255 : 0;
  }
  if (report) {
    report->regions = local.regions;
    report->regions_removed = local.regions_removed;
    report->removed_area = local.removed_area;
    report->largest_removed_area = local.largest_removed_area;
  }
  return out;
}

cv::Mat fill_holes(const cv::Mat& mask, const MorphologyOptions& options, MorphologyReport* report) {
  CV_Assert(mask.type() == CV_8UC1);
  cv::Mat background = mask == 0;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(background, labels, stats, centroids, 4, CV_32S);
  std::vector<std::uint8_t> fill(n, 0);
  MorphologyReport local;
  for (int i = 1; i < n; ++i) {
    const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    const bool touches_border = x == 0 || y == 0 || x + w == mask.cols || y + h == mask.rows;
    if (touches_border) continue;
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (options.keep_holes_above >= 0 && area > options.keep_holes_above) {
      ++local.holes_kept;
      continue;
    }
    fill[i] = 1;
    ++local.holes_filled;
    local.filled_area += area;
  }
  cv::Mat out(mask.size(), CV_8U);
  for (int y = 0; y < mask.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < mask.cols; ++x) o[x] = (m[x] || fill[l[x]]) ? 255 : 0;
  }
  if (report) {
    report->holes_filled = local.holes_filled;
    report->filled_area = local.filled_area;
    report->holes_kept = local.holes_kept;
  }
  return out;
}

cv::Mat clean_mask(const cv::Mat& mask, const MorphologyOptions& options, MorphologyReport* report) {
  return fill_holes(keep_regions(mask, options, report), options, report);
}

}  // namespace celkit::segment
