#pragma once
// Skeletal coordinates and the fit of a key's skeleton from another's (TweenMaker Sec. 3.1).
//
// A point's skeletal coordinates relative to a bone from joint J0 to joint J1 are s = (u, v) with
//   q = J0 + u (J1 - J0) + v perp(J1 - J0),   perp(x, y) = (-y, x):
// u runs along the bone (0 at J0, 1 at J1), v across it, both in bone lengths. A bone that turns,
// moves or changes length carries its points with it; one that stretches stretches them (squash
// and stretch).
//
// The other key's skeleton is fitted bone by bone: the affine A with A q_i = s_i in the least-
// squares sense (eqs. 1-4; s_i the skeletal coordinates of the points attached to the bone in the
// key whose skeleton is known, q_i the corresponding points in the other key), and the bone's ends
// b1 = A^-1 (0, 0, 1), b2 = A^-1 (1, 0, 1). The ends that belong to one joint are averaged.
#include <optional>
#include <utility>
#include <vector>

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

#include <celkit/tween/skeleton.h>

namespace celkit::tween {

cv::Point2d skeletal_coordinates(cv::Point2d q, cv::Point2d j0, cv::Point2d j1);
cv::Point2d from_skeletal_coordinates(cv::Point2d s, cv::Point2d j0, cv::Point2d j1);

// One attached point: its skeletal coordinates on the known key, and where it is on the other.
struct BoneCorrespondence {
  cv::Point2d s, q;
};

// The bone's two ends on the other key by eqs. 2-4. Points that span no area (all on one line)
// leave A singular: the bone's similarity transform is fitted instead (q = J0 + u d + v perp(d)
// in the least-squares sense), which needs two points of distinct coordinates. nullopt with fewer.
// The paper's points are matched by hand; an automatic correspondence has wrong pairs, which
// plain least squares follows, so the fit is trimmed: points that the fitted bone carries more
// than 3 median residuals (and 2 px) away from their partners are dropped, and the bone fitted
// again, up to 4 times. The first trimming is measured from a `guess` of the bone's ends if given,
// else from the similarity of least median of squares (which holds while fewer than half the
// pairs are wrong; a least-squares fit to every point does not).
std::optional<std::pair<cv::Point2d, cv::Point2d>> fit_bone(
    const std::vector<BoneCorrespondence>& points,
    const std::optional<std::pair<cv::Point2d, cv::Point2d>>& guess = std::nullopt);

// Key B's skeleton from key A's: every bone fitted to its points (`attached[k]` for bone k), the
// ends of one joint averaged. A joint none of whose bones could be fitted moves by
// `global_motion` (key A to key B, 2x3). The sketched paths are key A's. `guess`, if given, is
// key B's skeleton as guessed (with a's ids): each bone's fit starts from it.
Skeleton fit_skeleton(const Skeleton& a, const std::vector<std::vector<BoneCorrespondence>>& attached,
                      const cv::Matx23d& global_motion, const Skeleton* guess = nullptr);

}  // namespace celkit::tween
