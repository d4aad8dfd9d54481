#pragma once
// `celkit skeleton propose`: a first disjoint skeleton for a key, for the animator to correct
// (beyond TweenMaker, whose animator places every bone). The key's drawing is filled into its
// silhouette (segment/line_art_fill: the region its lines enclose, across their gaps; first, free
// ends that are each other's nearest, within a quarter of the drawing's diagonal, are joined, so
// that a limb drawn open at its end closes there), and the
// silhouette's medial axis is traced as a graph. End branches that are bumps of the outline
// rather than limbs are pruned: an end branch shorter than `spur_radii` times the silhouette's
// half width where it leaves the axis. Each remaining branch is split into straight bones where
// it bends by more than `bend_radii` of its own mean half width (Douglas-Peucker): a limb bends at
// a joint, and within a limb's own half width any line through it is straight enough. Branch
// points and bends become joints shared by the bones that meet there; each part of the
// silhouette (a drawing of several pieces) gets its own part of the skeleton.
#include <filesystem>

#include <opencv2/core/mat.hpp>

#include <celkit/core/stroke_graph.h>
#include <celkit/tween/skeleton.h>

namespace celkit::pipeline {

struct SkeletonProposalOptions {
  double spur_radii = 2.0;
  double bend_radii = 1.0;
  double min_part_share = 0.02;  // silhouette parts smaller than this share of the largest are left out
  double mouth_share = 0.25;     // open ends up to this share of the drawing's diagonal apart are closed
};

struct SkeletonProposal {
  tween::Skeleton skeleton;
  cv::Mat silhouette;  // CV_8U 0/255, the parts the skeleton was found in
};

SkeletonProposal propose_skeleton(const StrokeGraph& key, const SkeletonProposalOptions& options = {});

// The key's lines over its silhouette (light grey), the bones and joints on top, labelled. RGB.
cv::Mat skeleton_preview(const StrokeGraph& key, const SkeletonProposal& proposal);

// The command: the key (any form read_tween_key takes) to `output` (the skeleton JSON) and, beside
// it, the preview (`output` with the extension .png), both atomically. Throws InputError naming
// the file for bad input, or if the drawing encloses nothing to place a bone in.
struct SkeletonProposalSummary {
  std::size_t joints = 0, bones = 0, parts = 0;
  std::filesystem::path preview;
};
SkeletonProposalSummary run_skeleton_proposal(const std::filesystem::path& key, const std::filesystem::path& output,
                                              const SkeletonProposalOptions& options = {});

}  // namespace celkit::pipeline
