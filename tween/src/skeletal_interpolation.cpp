#include <celkit/tween/skeletal_interpolation.h>

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include <celkit/core/error.h>
#include <celkit/tween/skeleton_fit.h>

namespace celkit::tween {
namespace {

constexpr double kShortestFittedBone = 0.5;  // px: a fitted bone shorter than this keeps key A's coordinates
// Closest-point rounds of the fit: until no joint moves kSettledPx or more, at most this many.
constexpr int kClosestPointRounds = 30;
constexpr double kSettledPx = 0.05;

// The point of the segment from a to b nearest p.
cv::Point2d closest_on_segment(cv::Point2d p, cv::Point2d a, cv::Point2d b) {
  const cv::Point2d d = b - a;
  const double l2 = d.dot(d);
  return l2 > 0 ? a + std::clamp((p - a).dot(d) / l2, 0.0, 1.0) * d : a;
}

double distance_to_segment(cv::Point2d p, cv::Point2d a, cv::Point2d b) { return cv::norm(p - closest_on_segment(p, a, b)); }

// The point of the polyline nearest p.
cv::Point2d nearest_point(const Polyline& line, cv::Point2d p) {
  cv::Point2d best = line.front();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const cv::Point2d q = closest_on_segment(p, line[i], line[i + 1]);
    if (cv::norm(p - q) < cv::norm(p - best)) best = q;
  }
  return best;
}

bool share_a_joint(const Skeleton::Bone& x, const Skeleton::Bone& y) {
  return x.from == y.from || x.from == y.to || x.to == y.from || x.to == y.to;
}

// The bones a stroke's vertices may attach to: those the edits name, else all.
std::vector<int> allowed_bones(const SkeletalOptions& o, int stroke) {
  std::vector<int> out;
  const auto it = o.attach.find(stroke);
  if (it == o.attach.end()) {
    for (std::size_t k = 0; k < o.a.bones.size(); ++k) out.push_back(static_cast<int>(k));
    return out;
  }
  for (const std::string& id : it->second) {
    const int k = o.a.bone_index(id);
    if (k < 0) throw InputError("attach: stroke " + std::to_string(stroke) + " names the missing bone \"" + id + "\"");
    out.push_back(k);
  }
  return out;
}

}  // namespace

std::vector<SkeletalInterpolation::Influence> SkeletalInterpolation::influences(const Skeleton& a, const std::vector<int>& allowed,
                                                                               cv::Point2d p) {
  std::vector<double> d;
  for (int k : allowed) d.push_back(distance_to_segment(p, a.from(a.bones[k]), a.to(a.bones[k])));
  const std::size_t nearest = std::min_element(d.begin(), d.end()) - d.begin();
  const int k1 = allowed[nearest];
  const double reach = std::max(d[nearest], 1.0);
  Vertex v{{k1, 1.0, {}, {}}};
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    const double w = 1 - (d[i] - d[nearest]) / reach;
    if (i != nearest && w > 0 && share_a_joint(a.bones[k1], a.bones[allowed[i]])) v.push_back({allowed[i], w, {}, {}});
  }
  double total = 0;
  for (const Influence& f : v) total += f.weight;
  for (Influence& f : v) f.weight /= total, f.sa = skeletal_coordinates(p, a.from(a.bones[f.bone]), a.to(a.bones[f.bone]));
  return v;
}

int bone_of_stroke(const SkeletalOptions& o, int stroke, cv::Point2d p) {
  return SkeletalInterpolation::influences(o.a, allowed_bones(o, stroke), p).front().bone;
}

cv::Point2d carry_by_skeleton(const SkeletalOptions& o, int stroke, cv::Point2d p) {
  CV_Assert(o.b);
  cv::Point2d out(0, 0);
  for (const auto& f : SkeletalInterpolation::influences(o.a, allowed_bones(o, stroke), p)) {
    const auto& bone = o.b->bones[o.b->bone_index(o.a.bones[f.bone].id)];
    out += f.weight * from_skeletal_coordinates(f.sa, o.b->from(bone), o.b->to(bone));
  }
  return out;
}

SkeletalInterpolation::SkeletalInterpolation(const SkeletalOptions& o, const std::vector<CorrespondingStroke>& strokes,
                                             const cv::Matx23d& global_motion, const Skeleton* guess_b)
    : a_(o.a) {
  if (a_.bones.empty()) throw InputError("skeletal interpolation: the skeleton has no bones");
  // Attachment and blending weights, from key A's positions.
  for (const CorrespondingStroke& s : strokes) {
    const std::vector<int> allowed = allowed_bones(o, s.id);
    std::vector<Vertex>& out = vertices_.emplace_back();
    for (const cv::Point2d& p : *s.a) out.push_back(influences(a_, allowed, p));
  }
  if (o.b) {
    b_ = *o.b;
  } else {
    b_ = fit_b(strokes, global_motion, guess_b);
    fitted_b_ = true;
  }
  for (std::size_t c = 0; c < strokes.size(); ++c) {
    for (std::size_t i = 0; i < vertices_[c].size(); ++i) {
      for (Influence& f : vertices_[c][i]) {
        const auto& bone = b_.bones[b_.bone_index(a_.bones[f.bone].id)];
        const cv::Point2d j0 = b_.from(bone), j1 = b_.to(bone);
        f.sb = cv::norm(j1 - j0) < kShortestFittedBone ? f.sa : skeletal_coordinates((*strokes[c].b)[i], j0, j1);
      }
    }
  }
  motion_.emplace(a_, b_);
}

// Sec. 3.1: each bone fitted to the points attached to it (their nearest bone). Without a guess,
// each point's partner is its corresponding vertex. From a guess, the fit is iterated as closest
// points: each point carried by the skeleton fitted so far is paired with the nearest point of
// its matched stroke, so that vertices that slide along their stroke (the two keys' strokes
// seldom end at the same places) do not pull the bones along it. The rounds stop once no joint
// moves 0.05 px, after 30 at most.
Skeleton SkeletalInterpolation::fit_b(const std::vector<CorrespondingStroke>& strokes, const cv::Matx23d& global_motion,
                                      const Skeleton* guess) const {
  std::vector<std::vector<BoneCorrespondence>> attached(a_.bones.size());
  for (std::size_t c = 0; c < strokes.size(); ++c) {
    for (std::size_t i = 0; i < vertices_[c].size(); ++i) {
      const Influence& f = vertices_[c][i].front();
      attached[f.bone].push_back({f.sa, (*strokes[c].b)[i]});
    }
  }
  if (!guess) return fit_skeleton(a_, attached, global_motion);
  Skeleton b = *guess;
  for (int round = 0; round < kClosestPointRounds; ++round) {
    for (auto& points : attached) points.clear();
    for (std::size_t c = 0; c < strokes.size(); ++c) {
      for (const Vertex& v : vertices_[c]) {
        const Influence& f = v.front();
        const auto& bone = b.bones[b.bone_index(a_.bones[f.bone].id)];
        attached[f.bone].push_back({f.sa, nearest_point(*strokes[c].b, from_skeletal_coordinates(f.sa, b.from(bone), b.to(bone)))});
      }
    }
    const Skeleton next = fit_skeleton(a_, attached, global_motion, &b);
    double moved = 0;
    for (std::size_t j = 0; j < b.joints.size(); ++j) moved = std::max(moved, cv::norm(next.joints[j].position - b.joints[j].position));
    b = next;
    if (moved < kSettledPx) break;
  }
  return b;
}

Polyline SkeletalInterpolation::stroke_at(std::size_t index, double t) const {
  const std::vector<cv::Point2d> joints = motion_->at(t);
  Polyline out;
  for (const Vertex& v : vertices_.at(index)) {
    cv::Point2d p(0, 0);
    for (const Influence& f : v) {
      const auto& bone = a_.bones[f.bone];
      p += f.weight * from_skeletal_coordinates((1 - t) * f.sa + t * f.sb, joints[bone.from], joints[bone.to]);
    }
    out.push_back(p);
  }
  return out;
}

Skeleton SkeletalInterpolation::skeleton_at(double t) const {
  Skeleton s = a_;
  s.paths.clear();
  const std::vector<cv::Point2d> joints = motion_->at(t);
  for (std::size_t j = 0; j < joints.size(); ++j) s.joints[j].position = joints[j];
  return s;
}

std::vector<std::vector<int>> SkeletalInterpolation::attachment() const {
  std::vector<std::vector<int>> out;
  for (const auto& stroke : vertices_) {
    std::vector<int>& bones = out.emplace_back();
    for (const Vertex& v : stroke) bones.push_back(v.front().bone);
  }
  return out;
}

}  // namespace celkit::tween
