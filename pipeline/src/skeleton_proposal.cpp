#include <celkit/pipeline/skeleton_proposal.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/core/json_io.h>
#include <celkit/core/stroke_raster.h>
#include <celkit/pipeline/tween_keys.h>
#include <celkit/segment/line_art_fill.h>
#include <celkit/vectorize/graph_cleanup.h>
#include <celkit/vectorize/pixel_graph.h>
#include <celkit/vectorize/thinning.h>

namespace celkit::pipeline {
namespace {

// The drawing's lines with every open mouth closed: free ends that are each other's nearest free
// end, at most `mouth_share` of the drawing's diagonal apart, joined by a line (a sleeve or a
// limb drawn open at its end is closed there, as a person closing its outline would).
cv::Mat closed_lines(const StrokeGraph& key, double mouth_share) {
  cv::Mat ink = render_strokes(key, cv::Size(key.width, key.height));
  std::vector<cv::Point2d> ends;
  for (const auto& n : key.nodes)
    if (n.is_end()) ends.push_back(n.position);
  const cv::Rect box = cv::boundingRect(ink);
  const double reach = mouth_share * std::hypot(box.width, box.height);
  const auto nearest = [&](std::size_t i) {
    std::size_t best = i;
    for (std::size_t j = 0; j < ends.size(); ++j)
      if (j != i && (best == i || cv::norm(ends[j] - ends[i]) < cv::norm(ends[best] - ends[i]))) best = j;
    return best;
  };
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const std::size_t j = nearest(i);
    if (j > i && j < ends.size() && nearest(j) == i && cv::norm(ends[j] - ends[i]) <= reach)
      cv::line(ink, cv::Point(ends[i]), cv::Point(ends[j]), 255, 2);
  }
  return ink;
}

// The filled drawing, without parts too small to carry a bone.
cv::Mat silhouette_of(const StrokeGraph& key, double min_share, double mouth_share) {
  const cv::Mat filled = segment::fill_line_art(closed_lines(key, mouth_share));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(filled, labels, stats, centroids, 8);
  int largest = 0;
  for (int i = 1; i < n; ++i) largest = std::max(largest, stats.at<int>(i, cv::CC_STAT_AREA));
  cv::Mat out = cv::Mat::zeros(filled.size(), CV_8U);
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= min_share * largest) out.setTo(255, labels == i);
  return out;
}

// End branches shorter than `spur_radii` half widths at the node they leave, until none is left.
void prune_bumps(vectorize::PixelGraph& g, const cv::Mat& radius, double spur_radii) {
  for (bool pruned = true; pruned;) {
    pruned = false;
    for (auto& c : g.chains) {
      if (!c.alive) continue;
      const int df = g.degree(c.from), dt = g.degree(c.to);
      if (!((df == 1 && dt >= 3) || (dt == 1 && df >= 3))) continue;
      const cv::Point2d at = g.nodes[df >= 3 ? c.from : c.to].position;
      const float r = radius.at<float>(cv::Point(cvRound(at.x), cvRound(at.y)));
      if (g.length(c) < spur_radii * r) c.alive = false, pruned = true;
    }
    for (std::size_t n = 0; n < g.nodes.size(); ++n)
      if (g.nodes[n].alive && g.degree(static_cast<int>(n)) == 0) g.nodes[n].alive = false;
    vectorize::dissolve_passing_nodes(g);
  }
}

}  // namespace

SkeletonProposal propose_skeleton(const StrokeGraph& key, const SkeletonProposalOptions& o) {
  SkeletonProposal out;
  out.silhouette = silhouette_of(key, o.min_part_share, o.mouth_share);
  cv::Mat radius;
  cv::distanceTransform(out.silhouette, radius, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  vectorize::PixelGraph g = vectorize::trace_skeleton(vectorize::thin_ink(out.silhouette));
  prune_bumps(g, radius, o.spur_radii);
  tween::Skeleton& s = out.skeleton;
  std::map<int, int> joint_of_node;
  const auto joint_at = [&](cv::Point2d p) {
    s.joints.push_back({"j" + std::to_string(s.joints.size()), p});
    return static_cast<int>(s.joints.size()) - 1;
  };
  for (const auto& c : g.chains) {
    if (!c.alive || c.pixels.size() < 2) continue;
    double mean_radius = 0;
    for (const auto& p : c.pixels) mean_radius += radius.at<float>(p);
    mean_radius /= static_cast<double>(c.pixels.size());
    std::vector<cv::Point> bends;
    cv::approxPolyDP(c.pixels, bends, std::max(2.0, o.bend_radii * mean_radius), c.from == c.to);
    if (c.from == c.to) bends.push_back(bends.front());  // a loop comes back to its node
    std::vector<int> joints;
    for (std::size_t i = 0; i < bends.size(); ++i) {
      const bool end = i == 0 || i + 1 == bends.size();
      const int node = i == 0 ? c.from : c.to;
      if (end && joint_of_node.count(node)) joints.push_back(joint_of_node[node]);
      else joints.push_back(joint_at(cv::Point2d(bends[i])));
      if (end) joint_of_node[node] = joints.back();
    }
    for (std::size_t i = 0; i + 1 < joints.size(); ++i) {
      if (cv::norm(s.joints[joints[i]].position - s.joints[joints[i + 1]].position) < 1) continue;
      s.bones.push_back({"b" + std::to_string(s.bones.size()), joints[i], joints[i + 1]});
    }
  }
  return out;
}

cv::Mat skeleton_preview(const StrokeGraph& key, const SkeletonProposal& p) {
  cv::Mat sheet(p.silhouette.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  sheet.setTo(cv::Scalar(225, 225, 225), p.silhouette);
  sheet.setTo(cv::Scalar(90, 90, 90), render_strokes(key, sheet.size()));
  const auto at = [](cv::Point2d q) { return cv::Point(cvRound(q.x * 16), cvRound(q.y * 16)); };
  for (const auto& b : p.skeleton.bones) cv::line(sheet, at(p.skeleton.from(b)), at(p.skeleton.to(b)), {200, 40, 40}, 2, cv::LINE_AA, 4);
  for (const auto& j : p.skeleton.joints) {
    cv::circle(sheet, at(j.position), 4 * 16, {30, 90, 200}, 2, cv::LINE_AA, 4);
    cv::putText(sheet, j.id, cv::Point(j.position) + cv::Point(6, -6), cv::FONT_HERSHEY_SIMPLEX, 0.4, {30, 90, 200}, 1, cv::LINE_AA);
  }
  return sheet;
}

SkeletonProposalSummary run_skeleton_proposal(const std::filesystem::path& key_path, const std::filesystem::path& output,
                                              const SkeletonProposalOptions& options) {
  if (output.extension() != ".json") throw InputError(output.string() + ": the skeleton is written as .json");
  const StrokeGraph key = read_tween_key(key_path);
  const SkeletonProposal p = propose_skeleton(key, options);
  if (p.skeleton.bones.empty()) throw InputError(key_path.string() + ": the drawing encloses no region to place a bone in");
  SkeletonProposalSummary summary;
  summary.joints = p.skeleton.joints.size(), summary.bones = p.skeleton.bones.size();
  cv::Mat labels;
  summary.parts = static_cast<std::size_t>(cv::connectedComponents(p.silhouette, labels, 8) - 1);
  if (!output.parent_path().empty()) std::filesystem::create_directories(output.parent_path());
  summary.preview = std::filesystem::path(output).replace_extension(".png");
  write_image(summary.preview, skeleton_preview(key, p));
  write_json(output, tween::skeleton_json(p.skeleton));
  return summary;
}

}  // namespace celkit::pipeline
