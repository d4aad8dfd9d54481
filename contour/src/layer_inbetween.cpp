#include <celkit/contour/layer_inbetween.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include <celkit/contour/boundary_trace.h>
#include <celkit/contour/polygon_raster.h>
#include <celkit/core/error.h>

namespace celkit::contour {
namespace {

constexpr int kFrameMargin = 12;  // pixels of working frame around both aligned keys
constexpr double kConstraintSpacingPerPull = 2.0;

// Carr et al.'s constraints for one key: value 0 on every contour point, and +-epsilon at
// +-epsilon along the normal at every stride-th point where that off-surface point is valid.
// `to_frame` maps the key's image coordinates into the working frame (rotating normals by `turn`).
template <typename ToFrame>
void add_key_samples(const std::vector<Boundary>& boundaries, const cv::Mat& mask, double z, const ContourOptions& o,
                     double turn, ToFrame to_frame, std::vector<RbfSample>& samples) {
  const double eps = o.normal_offset;
  for (const auto& boundary : boundaries) {
    for (std::size_t i = 0; i < boundary.samples.size(); ++i) {
      const auto& s = boundary.samples[i];
      const cv::Point2d p = to_frame(s.position);
      samples.push_back({p.x, p.y, z, 0.0});
      if (i % static_cast<std::size_t>(std::max(1, o.normal_stride)) != 0) continue;
      const cv::Point2d n = rotate(turn, s.normal);
      // Carr et al.'s validity rule: the off-surface point's nearest edge must be its own, so the
      // shape must keep its side for 2 epsilon (else it sits on the opposite edge of a thin part).
      const auto keeps_side = [&](double sign) {
        for (double d : {eps, 2 * eps})
          if (inside_mask(mask, s.position + sign * d * s.normal) != (sign < 0)) return false;
        return true;
      };
      if (keeps_side(+1)) samples.push_back({p.x + eps * n.x, p.y + eps * n.y, z, eps});
      if (keeps_side(-1)) samples.push_back({p.x - eps * n.x, p.y - eps * n.y, z, -eps});
    }
  }
}

// The contour sample nearest to p (a user's constraint point; a brute-force search is plenty).
const BoundarySample& nearest_sample(const std::vector<Boundary>& boundaries, cv::Point2d p) {
  double best = std::numeric_limits<double>::infinity();
  const BoundarySample* nearest = &boundaries.front().samples.front();
  for (const auto& b : boundaries)
    for (const auto& s : b.samples)
      if (const double d = cv::norm(s.position - p); d < best) best = d, nearest = &s;
  return *nearest;
}

cv::Point2d nearest_normal(const std::vector<Boundary>& boundaries, cv::Point2d p) {
  return nearest_sample(boundaries, p).normal;
}

double nearest_distance(const std::vector<Boundary>& boundaries, cv::Point2d p) {
  return cv::norm(nearest_sample(boundaries, p).position - p);
}

cv::Rect bounds(const std::vector<cv::Point2d>& points) {
  double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (const auto& p : points) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  return cv::Rect(cv::Point(static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0))),
                  cv::Point(static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1));
}

// Sec. 4.2's alignment: the user's feature pairs if given, else the chosen method.
RigidMotion align_keys(const cv::Mat& mask_a, const cv::Mat& mask_b, const std::vector<Boundary>& boundaries_a,
                       const std::vector<Boundary>& boundaries_b, Alignment alignment, const LayerEdits& edits) {
  const RigidMotion centroids = centroid_alignment(mask_a, mask_b);
  if (!edits.pairs_a.empty() || !edits.pairs_b.empty()) return fit_rigid_motion(edits.pairs_a, edits.pairs_b, centroids.pivot);
  RigidMotion still = centroids;
  still.shift = {0, 0};
  switch (alignment) {
    case Alignment::None: return still;
    case Alignment::Centroid: return centroids;
    case Alignment::Icp: return icp_alignment(boundaries_a, boundaries_b, centroids);
    case Alignment::BestOverlap: break;
  }
  RigidMotion best_motion = still;
  double best = -1;
  for (const RigidMotion& candidate : {still, centroids, icp_alignment(boundaries_a, boundaries_b, centroids)}) {
    const double overlap = aligned_overlap(mask_a, mask_b, candidate);
    if (overlap > best + 1e-9) best = overlap, best_motion = candidate;
  }
  return best_motion;
}

// The working frame: a crop of key A's image coordinates around key A and the aligned key B.
cv::Rect working_frame(const std::vector<Boundary>& boundaries_a, const std::vector<Boundary>& boundaries_b,
                       const RigidMotion& motion) {
  std::vector<cv::Point2d> extent;
  for (const auto& b : boundaries_a)
    for (const auto& s : b.samples) extent.push_back(s.position);
  for (const auto& b : boundaries_b)
    for (const auto& s : b.samples) extent.push_back(motion.inverse_at(1.0, s.position));
  cv::Rect frame = bounds(extent);
  frame.x -= kFrameMargin, frame.y -= kFrameMargin, frame.width += 2 * kFrameMargin, frame.height += 2 * kFrameMargin;
  return frame;
}

// Both keys' masks in the working frame: A cropped, B pulled back by the alignment (frame pixel
// x sits at B's image point motion(x + origin)).
void keys_in_frame(const cv::Mat& mask_a, const cv::Mat& mask_b, const cv::Rect& frame, LayerSurface& layer) {
  cv::Mat padded_a(frame.size(), CV_8U, cv::Scalar(0));
  const cv::Rect overlap = frame & cv::Rect(0, 0, mask_a.cols, mask_a.rows);
  const cv::Mat binary_a = mask_a(overlap) != 0;
  binary_a.copyTo(padded_a(overlap - frame.tl()));
  layer.inside_a = padded_a;
  const cv::Point2d origin(frame.tl());
  cv::Matx23d to_b = layer.motion.matrix_at(1.0);
  to_b(0, 2) += to_b(0, 0) * origin.x + to_b(0, 1) * origin.y;
  to_b(1, 2) += to_b(1, 0) * origin.x + to_b(1, 1) * origin.y;
  cv::warpAffine(mask_b != 0, layer.inside_b, cv::Mat(to_b), frame.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP,
                 cv::BORDER_CONSTANT, 0);
}

// A user's constraint point (Sec. 4.2) in key A's frame, and how far it pulls the contour: its
// distance from the nearer of the two keys' contours.
struct Pull {
  cv::Point2d position;
  double reach = 0;
};

std::vector<Pull> constraint_pulls(const LayerEdits& edits, const RigidMotion& motion,
                                   const std::vector<Boundary>& boundaries_a, const std::vector<Boundary>& boundaries_b) {
  std::vector<Pull> pulls;
  for (const auto& c : edits.constraints) {
    if (!(c.t > 0 && c.t < 1)) throw InputError("contour: a constraint point's t must lie in (0, 1)");
    const cv::Point2d p = motion.inverse_at(c.t, c.position);
    pulls.push_back({p, std::min(nearest_distance(boundaries_a, p), nearest_distance(boundaries_b, motion.at(1.0, p)))});
  }
  return pulls;
}

// Each constraint point on the surface at z = t D, with its off-surface pair along a normal
// blended from the keys'; the disc from it back to the keys' contours joins the sampled band.
void add_constraint_samples(const LayerEdits& edits, const std::vector<Pull>& pulls, const ContourOptions& options,
                            const std::vector<Boundary>& boundaries_a, const std::vector<Boundary>& boundaries_b,
                            cv::Size frame, LayerSurface& layer) {
  const cv::Point2d origin(layer.origin);
  for (std::size_t i = 0; i < edits.constraints.size(); ++i) {
    const auto& c = edits.constraints[i];
    const auto& [p, reach] = pulls[i];
    const cv::Point2d na = nearest_normal(boundaries_a, p);
    const cv::Point2d nb = rotate(-layer.motion.angle, nearest_normal(boundaries_b, layer.motion.at(1.0, p)));
    cv::Point2d n = (1 - c.t) * na + c.t * nb;
    const double z = c.t * layer.key_spacing, eps = options.normal_offset;
    const cv::Point2d q = p - origin;
    layer.samples.push_back({q.x, q.y, z, 0.0});
    if (layer.guided.empty()) layer.guided = cv::Mat(frame, CV_8U, cv::Scalar(0));
    cv::circle(layer.guided, cv::Point(cvRound(q.x), cvRound(q.y)), static_cast<int>(std::ceil(reach)) + 2, 255, cv::FILLED);
    if (const double len = cv::norm(n); len > 1e-9) {
      n *= 1.0 / len;
      layer.samples.push_back({q.x + eps * n.x, q.y + eps * n.y, z, eps});
      layer.samples.push_back({q.x - eps * n.x, q.y - eps * n.y, z, -eps});
    }
  }
}

}  // namespace

LayerSurface fit_layer_surface(const cv::Mat& mask_a, const cv::Mat& mask_b, const ContourOptions& options,
                               const LayerEdits& edits) {
  if (mask_a.size() != mask_b.size()) throw InputError("contour: the two keys' layer masks differ in size");
  if (!(options.key_spacing > 0)) throw InputError("contour: the key spacing must be positive");
  LayerSurface layer;
  layer.area_a = cv::countNonZero(mask_a), layer.area_b = cv::countNonZero(mask_b);
  const auto boundaries_a = trace_boundaries(mask_a), boundaries_b = trace_boundaries(mask_b);
  if (boundaries_a.empty() || boundaries_b.empty()) {
    throw InputError("contour: a layer is empty (or only specks) in one key");
  }
  layer.centroid_a = mask_centroid(mask_a), layer.centroid_b = mask_centroid(mask_b);

  // Alignment (Sec. 4.2): centroids, or ICP from the user's pairs or from the contours.
  layer.motion = align_keys(mask_a, mask_b, boundaries_a, boundaries_b, options.alignment, edits);
  const cv::Rect frame = working_frame(boundaries_a, boundaries_b, layer.motion);
  layer.origin = frame.tl();
  keys_in_frame(mask_a, mask_b, frame, layer);

  // A constraint point pulls the contour away from where the keys put it. The surface can lean
  // over only so far between the key planes: thinner than twice the pull, it closes into a
  // bubble around the point instead of bending out to it. So the slab grows with the pull.
  const std::vector<Pull> pulls = constraint_pulls(edits, layer.motion, boundaries_a, boundaries_b);
  double pull = 0;
  for (const Pull& p : pulls) pull = std::max(pull, p.reach);
  layer.key_spacing = std::max(options.key_spacing, kConstraintSpacingPerPull * pull);

  // Carr et al.'s constraints of both keys, then the user's points.
  const cv::Point2d origin(frame.tl());
  add_key_samples(boundaries_a, mask_a, 0.0, options, 0.0, [&](cv::Point2d p) { return p - origin; }, layer.samples);
  add_key_samples(boundaries_b, mask_b, layer.key_spacing, options, -layer.motion.angle,
                  [&](cv::Point2d p) { return layer.motion.inverse_at(1.0, p) - origin; }, layer.samples);
  add_constraint_samples(edits, pulls, options, boundaries_a, boundaries_b, frame.size(), layer);
  layer.surface = std::make_unique<RbfInterpolant>(layer.samples, options.rbf);
  return layer;
}

LayerMesh mesh_layer_surface(const LayerSurface& layer, const SlabSampling& sampling) {
  SlabMesh slab = mesh_implicit_slab(*layer.surface, layer.inside_a, layer.inside_b, layer.key_spacing, sampling,
                                     layer.guided);
  MeshSlicer slicer(slab.mesh);
  return {std::move(slab), std::move(slicer)};
}

LayerSlice place_slice(const LayerSurface& layer, const LayerMesh& mesh, double t, cv::Size size) {
  if (!(t >= 0 && t <= 1)) throw InputError("contour: t must lie in [0, 1]");
  LayerSlice result;
  // The slice in key A's image frame, turned part way by the alignment's rotation.
  const cv::Point2d origin(layer.origin);
  std::vector<Polygon> polygons;
  if (t == 0 || t == 1) {
    // The keys themselves: their planes are where the data is, so read the data's own contour.
    const cv::Mat& key = t == 0 ? layer.inside_a : layer.inside_b;
    for (const auto& b : trace_boundaries(key)) {
      Polygon p;
      for (const auto& s : b.samples) p.push_back(s.position);
      polygons.push_back(std::move(p));
    }
  } else {
    polygons = mesh.slicer.slice(t * layer.key_spacing);
  }
  const double turn = t * layer.motion.angle;
  for (auto& polygon : polygons)
    for (auto& p : polygon) p = rotate(turn, p + origin - layer.motion.pivot) + layer.motion.pivot;
  for (const auto& polygon : polygons)
    for (const auto& p : polygon)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw NumericError("contour: the slice is not finite");
  if (polygons.empty()) throw NumericError("contour: the surface has no slice at t = " + std::to_string(t));

  // Sec. 4.1: centroid and area of the slice, then placed at the interpolated centroid and
  // scaled to the interpolated area.
  std::vector<cv::Point2d> all;
  for (const auto& polygon : polygons) all.insert(all.end(), polygon.begin(), polygon.end());
  const cv::Rect box = bounds(all);
  std::vector<Polygon> local = polygons;
  for (auto& polygon : local)
    for (auto& p : polygon) p -= cv::Point2d(box.tl());
  const cv::Mat raster = rasterize_polygons(local, box.size() + cv::Size(1, 1));
  const cv::Moments m = cv::moments(raster, true);
  if (m.m00 <= 0) throw NumericError("contour: the slice at t = " + std::to_string(t) + " encloses no pixel");
  const cv::Point2d centre = cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) + cv::Point2d(box.tl());
  const cv::Point2d target = (1 - t) * layer.centroid_a + t * layer.centroid_b;
  const double area = (1 - t) * layer.area_a + t * layer.area_b;
  result.area_before_scaling = m.m00;
  result.scale = std::sqrt(area / m.m00);
  for (auto& polygon : polygons)
    for (auto& p : polygon) p = (p - centre) * result.scale + target;
  result.polygons = std::move(polygons);
  result.mask = rasterize_polygons(result.polygons, size);
  return result;
}

LayerInbetween::LayerInbetween(const cv::Mat& mask_a, const cv::Mat& mask_b, const ContourOptions& options,
                               const LayerEdits& edits)
    : size_(mask_a.size()),
      surface_(fit_layer_surface(mask_a, mask_b, options, edits)),
      mesh_(mesh_layer_surface(surface_, options.sampling)) {}

}  // namespace celkit::contour
