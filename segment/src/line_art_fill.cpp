#include <celkit/segment/line_art_fill.h>

#include <limits>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <opencv2/imgproc.hpp>

namespace celkit::segment {
namespace {

using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
struct Arc {
  double capacity = 0, residual = 0;
  Traits::edge_descriptor reverse;
};
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property, Arc>;

// The graph over the paper pixels of a region: one vertex per paper pixel, the ink merged into
// the sink (character) and the region's outer ring of paper tied to the source (background).
class CutGraph {
 public:
  CutGraph(const cv::Mat& ink, const LineArtFillOptions& options) : ink_(ink), vertex_(ink.size(), CV_32S, -1) {
    int n = 0;
    for (int y = 0; y < ink.rows; ++y)
      for (int x = 0; x < ink.cols; ++x)
        if (!ink.at<std::uint8_t>(y, x)) vertex_.at<int>(y, x) = n++;
    graph_ = Graph(n + 2);
    source_ = n, sink_ = n + 1;
    const double paper = 1 + options.paper_cut_cost, beside_ink = 1;
    for (int y = 0; y < ink.rows; ++y)
      for (int x = 0; x < ink.cols; ++x) {
        const int p = vertex_.at<int>(y, x);
        if (p < 0) continue;
        if (x == 0 || y == 0 || x == ink.cols - 1 || y == ink.rows - 1) arc(source_, p, kHard);
        double to_ink = 0;
        for (const cv::Point d : {cv::Point(1, 0), cv::Point(0, 1), cv::Point(-1, 0), cv::Point(0, -1)}) {
          const cv::Point q(x + d.x, y + d.y);
          if (q.x < 0 || q.y < 0 || q.x >= ink.cols || q.y >= ink.rows) continue;
          const int v = vertex_.at<int>(q);
          if (v < 0)
            to_ink += beside_ink;
          else if (d.x + d.y > 0)  // each paper-paper pair once, both directions
            arc(p, v, paper, paper);
        }
        if (to_ink > 0) arc(p, sink_, to_ink);
      }
  }

  // The minimum cut; returns 255 where a pixel is on the character's side.
  cv::Mat cut() {
    std::vector<boost::default_color_type> colour(boost::num_vertices(graph_));
    const auto index = boost::get(boost::vertex_index, graph_);
    boost::boykov_kolmogorov_max_flow(graph_, boost::get(&Arc::capacity, graph_), boost::get(&Arc::residual, graph_),
                                      boost::get(&Arc::reverse, graph_),
                                      boost::make_iterator_property_map(colour.begin(), index), index, source_, sink_);
    // Boost colours the source's side black.
    cv::Mat character(ink_.size(), CV_8U);
    for (int y = 0; y < ink_.rows; ++y)
      for (int x = 0; x < ink_.cols; ++x) {
        const int p = vertex_.at<int>(y, x);
        character.at<std::uint8_t>(y, x) = p < 0 || colour[p] != boost::black_color ? 255 : 0;
      }
    return character;
  }

 private:
  static constexpr double kHard = std::numeric_limits<double>::max() / 16;

  void arc(int from, int to, double capacity, double back = 0) {
    const auto forward = boost::add_edge(from, to, graph_).first, reverse = boost::add_edge(to, from, graph_).first;
    graph_[forward].capacity = capacity;
    graph_[reverse].capacity = back;
    graph_[forward].reverse = reverse;
    graph_[reverse].reverse = forward;
  }

  const cv::Mat& ink_;
  cv::Mat vertex_;  // CV_32S: the vertex of each paper pixel, -1 on ink
  Graph graph_;
  int source_ = 0, sink_ = 0;
};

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
  CutGraph graph(region_ink, options);
  graph.cut().copyTo(out(box));
  if (report) report->closed_area = cv::countNonZero(out) - cv::countNonZero(ink);
  return out;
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
