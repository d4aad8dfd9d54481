#pragma once
// Skeletal interpolation (TweenMaker Sec. 3): matched strokes moved by a disjoint skeleton. Every
// stroke vertex is attached to a bone of key A's skeleton and has skeletal coordinates relative to
// it in each key (skeleton_fit.h); in an inbetween the joints move along their paths
// (joint_motion.h) and the coordinates are interpolated linearly relative to the bone.
//
// Attachment: to the nearest bone (by distance to the segment), among all bones or among those
// the edits allow for the stroke. Where a line passes from one bone to a bone joined to it (an
// elbow's outline), a vertex follows both, blended: with d1 its distance to the nearest bone and
// d its distance to a bone sharing a joint with it, that bone weighs max(0, 1 - (d - d1) / d1)
// against the nearest bone's 1 (d1 at least a pixel), the weights normalised. On the bisector of
// the two bones the vertex follows each by half, and it follows the nearest alone once the other
// is twice as far: the outline bends round the joint instead of tearing there. The weights depend
// on the vertex's position only, so strokes that meet at a node keep meeting.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/matx.hpp>

#include <celkit/core/polyline.h>
#include <celkit/tween/joint_motion.h>
#include <celkit/tween/skeleton.h>

namespace celkit::tween {

struct SkeletalOptions {
  Skeleton a;
  std::optional<Skeleton> b;  // fitted from the correspondence when absent
  // Key A stroke id -> the bones its vertices may attach to (the edits' "attach").
  std::map<int, std::vector<std::string>> attach;
};

// A matched stroke: key A's stroke id and its corresponding vertices in the two keys.
struct CorrespondingStroke {
  int id = 0;
  const Polyline* a = nullptr;
  const Polyline* b = nullptr;
};

class SkeletalInterpolation {
 public:
  struct Influence {
    int bone = 0;
    double weight = 1;
    cv::Point2d sa, sb;  // skeletal coordinates in key A and key B
  };
  // The bones (among `allowed`, indices into a's bones) a point of key A follows, the nearest
  // first, their weights summing to 1, and its coordinates sa relative to each.
  static std::vector<Influence> influences(const Skeleton& a, const std::vector<int>& allowed, cv::Point2d p);

  // Throws InputError for an attachment to a bone the skeleton does not have. `guess_b`, if
  // given, is where key B's skeleton is expected: its fit starts there (fit_skeleton).
  SkeletalInterpolation(const SkeletalOptions& options, const std::vector<CorrespondingStroke>& strokes,
                        const cv::Matx23d& global_motion, const Skeleton* guess_b = nullptr);

  Polyline stroke_at(std::size_t index, double t) const;  // index into the constructor's strokes
  Skeleton skeleton_at(double t) const;
  const Skeleton& skeleton_a() const { return a_; }
  const Skeleton& skeleton_b() const { return b_; }
  bool fitted_b() const { return fitted_b_; }
  // Each stroke's vertices' nearest bone (an index into the bones).
  std::vector<std::vector<int>> attachment() const;

 private:
  using Vertex = std::vector<Influence>;  // the nearest bone first
  Skeleton fit_b(const std::vector<CorrespondingStroke>& strokes, const cv::Matx23d& global_motion,
                 const Skeleton* guess) const;
  Skeleton a_, b_;
  bool fitted_b_ = false;
  std::vector<std::vector<Vertex>> vertices_;
  std::optional<JointMotion> motion_;
};

// The bone a point of stroke `stroke` of key A is attached to (an index into options.a's bones).
int bone_of_stroke(const SkeletalOptions& options, int stroke, cv::Point2d p);

// Where a point of stroke `stroke` of key A goes when key A's skeleton moves onto key B's
// (`options.b`, which must be set), its skeletal coordinates kept: the attachment and blending
// of the interpolation at t = 1 for a stroke that keeps its shape. Guides the matching.
cv::Point2d carry_by_skeleton(const SkeletalOptions& options, int stroke, cv::Point2d p);

}  // namespace celkit::tween
