#pragma once
// The stroke chain graph of a key drawing (Kort Sec. 5.2): its chains and the relations among
// them, the unary and binary relations the rules (rules.h) read. From geometry:
//   closed(a)            the chain ends where it starts
//   isolatedStart(a)     an open chain's start touches no other chain; isolatedEnd(a) its end
//   endsAt(a, b)         an end of a touches b's interior at a clear angle (a T-junction; ends
//                        that meet end to end make the chains adjacent, not one above the
//                        other, and a line that ends nearly along another leaves which is
//                        above to chance)
//   included(a, b)       a lies inside the closed chain b: 90 % of 16 points along it (crossing
//                        tests, cv::pointPolygonTest)
//   startEndInside(a, b) an end of a lies inside the closed chain b, which does not include a
// from the user: shareGroup(a, b) (the edits' groups), and derived as the paper defines them:
//   contour(a) = no b includes a;  isolated(a) = isolatedStart and isolatedEnd;
//   dangling(a) = isolatedStart xor isolatedEnd;  above(a, b) = endsAt(b, a) and not dangling(b),
//   and not the same with a and b exchanged (two chains that each end on the other say nothing
//   of which is above);
//   leaving(a, b) = startEndInside(a, b) and above(a, b).
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/kort/stroke_chains.h>

namespace celkit::kort {

// Where a chain's translation is measured from (Sec. 5.4.2: "relative to the enclosing stroke
// chain's or canvas' centroid"): the centroid of its container, or of the whole drawing, and
// the spread of that shape (the symmetric square root of its points' covariance, px). Two
// frames give the motion that a chain at rest in its container makes: the container's
// translation and its squash and stretch (frame_motion).
struct Frame {
  cv::Point2d centre;
  cv::Matx22d spread = cv::Matx22d::eye();
};

class ChainGraph {
 public:
  // `groups` are lists of chain ids (checked by the caller).
  ChainGraph(std::vector<Chain> chains, cv::Size canvas, const std::vector<std::vector<int>>& groups = {},
             const GroupingOptions& options = {});

  const std::vector<Chain>& chains() const { return chains_; }
  std::size_t size() const { return chains_.size(); }

  bool closed(std::size_t a) const { return chains_[a].closed; }
  bool isolated_start(std::size_t a) const { return isolated_start_[a]; }
  bool isolated_end(std::size_t a) const { return isolated_end_[a]; }
  bool ends_at(std::size_t a, std::size_t b) const { return at(ends_at_, a, b); }
  bool included(std::size_t a, std::size_t b) const { return at(included_, a, b); }
  bool start_end_inside(std::size_t a, std::size_t b) const { return at(start_end_inside_, a, b); }
  bool share_group(std::size_t a, std::size_t b) const { return at(share_group_, a, b); }
  bool has_groups() const { return has_groups_; }

  bool contour(std::size_t a) const { return container_[a] < 0; }
  bool isolated(std::size_t a) const { return isolated_start_[a] && isolated_end_[a]; }
  bool dangling(std::size_t a) const { return isolated_start_[a] != isolated_end_[a]; }
  bool above(std::size_t a, std::size_t b) const { return layered(a, b) && !layered(b, a); }
  bool leaving(std::size_t a, std::size_t b) const { return start_end_inside(a, b) && above(a, b); }

  // The smallest closed chain that includes a, or -1 (a contour).
  int container(std::size_t a) const { return container_[a]; }
  // What a chain's translation is measured against (Sec. 5.4.2): its container's frame, or for
  // a contour the whole drawing's (the canvas' own centre would charge a drawing that moves as
  // a whole for every chain).
  const Frame& frame(std::size_t a) const { return container_[a] < 0 ? drawing_ : frames_[static_cast<std::size_t>(container_[a])]; }
  // Which frame that is: the container's index, or -1 for the drawing's.
  int frame_index(std::size_t a) const { return container_[a]; }
  const Frame& frame_at(int index) const { return index < 0 ? drawing_ : frames_[static_cast<std::size_t>(index)]; }
  cv::Point2d centroid(std::size_t a) const { return centroids_[a]; }
  cv::Size canvas() const { return canvas_; }

 private:
  bool layered(std::size_t a, std::size_t b) const { return ends_at(b, a) && !dangling(b); }
  bool at(const std::vector<char>& m, std::size_t a, std::size_t b) const { return m[a * chains_.size() + b] != 0; }

  std::vector<Chain> chains_;
  cv::Size canvas_;
  std::vector<char> isolated_start_, isolated_end_;
  std::vector<char> ends_at_, included_, start_end_inside_, share_group_;  // n x n, row a
  std::vector<int> container_;
  std::vector<cv::Point2d> centroids_;
  std::vector<Frame> frames_;  // of each chain as a container
  Frame drawing_;
  bool has_groups_ = false;
};

// The linear part of the motion from frame a to frame b: b's spread times the inverse of a's,
// its stretches kept within [1/2, 2]; the identity where a frame is degenerate.
cv::Matx22d frame_motion(const Frame& a, const Frame& b);

}  // namespace celkit::kort
