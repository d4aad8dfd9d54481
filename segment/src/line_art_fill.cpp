#include <celkit/segment/line_art_fill.h>

#include <celkit/segment/morphology.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/detail/gcgraph.hpp>

namespace celkit::segment {
namespace {

// The cut over a region's paper pixels: one vertex per paper pixel, the ink merged into the
// sink (character), the region's outer ring of paper tied to the source (background). The
// max-flow is OpenCV's Boykov-Kolmogorov graph, the one GrabCut cuts with: terminal links are
// vertex weights there, which keeps a pixel grid's graph compact (3x faster than Boost.Graph's
// boykov_kolmogorov_max_flow on the drawings, same cut).
cv::Mat cut_region(const cv::Mat& ink, const LineArtFillOptions& options) {
  cv::Mat vertex(ink.size(), CV_32S, cv::Scalar(-1));
  int n = 0;
  for (int y = 0; y < ink.rows; ++y)
    for (int x = 0; x < ink.cols; ++x)
      if (!ink.at<std::uint8_t>(y, x)) vertex.at<int>(y, x) = n++;
  cv::detail::GCGraph<double> graph(n, 4 * n);
  for (int i = 0; i < n; ++i) graph.addVtx();
  const double paper = 1 + options.paper_cut_cost, beside_ink = 1, hard = 1e18;
  for (int y = 0; y < ink.rows; ++y)
    for (int x = 0; x < ink.cols; ++x) {
      const int p = vertex.at<int>(y, x);
      if (p < 0) continue;
      const bool ring = x == 0 || y == 0 || x == ink.cols - 1 || y == ink.rows - 1;
      double to_ink = 0;
      for (const cv::Point d : {cv::Point(1, 0), cv::Point(0, 1), cv::Point(-1, 0), cv::Point(0, -1)}) {
        const cv::Point q(x + d.x, y + d.y);
        if (q.x < 0 || q.y < 0 || q.x >= ink.cols || q.y >= ink.rows) continue;
        const int v = vertex.at<int>(q);
        if (v < 0)
          to_ink += beside_ink;
        else if (d.x + d.y > 0)  // each paper-paper pair once, both directions
          graph.addEdges(p, v, paper, paper);
      }
      graph.addTermWeights(p, ring ? hard : 0, to_ink);
    }
  graph.maxFlow();
  cv::Mat character(ink.size(), CV_8U);
  for (int y = 0; y < ink.rows; ++y)
    for (int x = 0; x < ink.cols; ++x) {
      const int p = vertex.at<int>(y, x);
      character.at<std::uint8_t>(y, x) = p < 0 || !graph.inSourceSegment(p) ? 255 : 0;
    }
  return character;
}

}  // namespace

cv::Mat fill_line_art(const cv::Mat& ink, const LineArtFillOptions& options, LineArtFillReport* report) {
  CV_Assert(ink.type() == CV_8UC1);
  cv::Mat out = cv::Mat::zeros(ink.size(), CV_8U);
  if (report) *report = {};
  if (cv::countNonZero(ink) == 0) return out;
  const cv::Rect frame(0, 0, ink.cols, ink.rows);
  cv::Rect box = cv::boundingRect(ink);
  box = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2) & frame;
  const cv::Mat region_ink = ink(box) != 0;
  cut_region(region_ink, options).copyTo(out(box));
  if (report) report->closed_area = cv::countNonZero(out) - cv::countNonZero(ink);
  return out;
}

double ink_coverage(const cv::Mat& ink, const LineArtFillOptions& options) {
  MorphologyOptions largest;
  largest.largest_only = true;
  const cv::Mat silhouette = keep_regions(fill_line_art(ink, options), largest);
  const int area = cv::countNonZero(silhouette);
  if (area == 0) return 1;
  return static_cast<double>(cv::countNonZero(silhouette & (ink != 0))) / area;
}

cv::Mat grow_outline(const cv::Mat& mask, const LineArtFillOptions& options) {
  CV_Assert(mask.type() == CV_8UC1);
  const int r = options.outline_margin;
  if (r <= 0) return mask != 0;
  cv::Mat grown;
  cv::dilate(mask != 0, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1}));
  return grown;
}

}  // namespace celkit::segment
