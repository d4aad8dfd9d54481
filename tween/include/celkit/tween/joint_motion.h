#pragma once
// How the joints of a skeleton move from key A to key B (TweenMaker Sec. 3.2). A joint with a
// path sketched by the animator follows it: the sketch fitted with a cubic Bezier curve, rotated
// and stretched to connect the joint's two key positions, and followed at even speed along its
// arc length. Every other joint moves on the arc its bones' rotation implies: from the joint of
// its part of the skeleton that moves least (the part's root, which moves on a straight line),
// each bone turns about the joint it is reached from, its angle and its length interpolated
// linearly. A straight line instead would shorten every turning bone in the middle.
#include <array>
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/core/polyline.h>
#include <celkit/tween/skeleton.h>
#include <celkit/tween/spiral_motion.h>

namespace celkit::tween {

// The cubic Bezier curve whose ends are the sketch's and whose two inner control points fit the
// sketch's points in the least-squares sense: from their chord-length parameters, each then moved
// by Newton's method to the curve's point nearest its sample, and the points fitted again.
std::array<cv::Point2d, 4> fit_cubic_bezier(const Polyline& sketch);
Polyline sample_bezier(const std::array<cv::Point2d, 4>& curve, int samples);

class JointMotion {
 public:
  // `a` and `b` have the same joints and bones (check_same_rig); the paths are `a`'s.
  JointMotion(const Skeleton& a, const Skeleton& b);

  // Every joint's position at t in [0, 1], indexed like the skeleton's joints.
  std::vector<cv::Point2d> at(double t) const;

 private:
  struct Step {
    int joint = 0;
    int parent = -1;  // the joint it hangs from, -1 for a root
  };
  std::vector<Step> order_;  // breadth first from each part's root
  std::vector<cv::Point2d> start_, end_;
  std::vector<SpiralMotion> paths_;  // per joint; a path set where the animator sketched one
};

}  // namespace celkit::tween
