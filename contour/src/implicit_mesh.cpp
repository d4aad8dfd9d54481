#include "celkit/contour/implicit_mesh.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Activate.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/VolumeToMesh.h>

#include "celkit/core/error.h"

namespace celkit::contour {
namespace {

constexpr float kBackground = 3.0f;  // |value| stored where the sign alone is known
constexpr int kMaxLevels = 6;

// Pixels whose 4-neighbourhood leaves `band`: where the sampled region meets the known region.
cv::Mat band_rim(const cv::Mat& band) {
  cv::Mat eroded;
  cv::erode(band, eroded, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}), {-1, -1}, 1,
            cv::BORDER_CONSTANT, 0);
  return band & ~eroded;
}

}  // namespace

SlabMesh mesh_implicit_slab(const RbfInterpolant& surface, const cv::Mat& inside_a, const cv::Mat& inside_b,
                            const SlabSampling& sampling) {
  if (inside_a.size() != inside_b.size()) throw InputError("slab meshing: the two key masks differ in size");
  const int levels = std::clamp(sampling.z_levels, 1, kMaxLevels);
  const double dz = sampling.key_spacing / levels;
  const cv::Mat a = inside_a != 0, b = inside_b != 0;
  const int rows = a.rows, cols = a.cols;

  // First band: where the keys disagree, and band_radius pixels around each key's edge.
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * sampling.band_radius + 1, 2 * sampling.band_radius + 1});
  cv::Mat edges_a, edges_b, band;
  cv::morphologyEx(a, edges_a, cv::MORPH_GRADIENT, disc);
  cv::morphologyEx(b, edges_b, cv::MORPH_GRADIENT, disc);
  band = edges_a | edges_b | (a ^ b);

  cv::Mat values(rows * cols, levels + 1, CV_32F, cv::Scalar(0));  // per pixel, per level
  std::vector<int> todo;
  std::vector<cv::Point2f> xy;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x)
      if (band.at<uchar>(y, x)) todo.push_back(y * cols + x), xy.emplace_back(static_cast<float>(x), static_cast<float>(y));
  std::vector<double> zs(static_cast<std::size_t>(levels + 1));
  for (int k = 0; k <= levels; ++k) zs[static_cast<std::size_t>(k)] = k * dz;
  std::vector<float> f(todo.size() * zs.size());
  surface.evaluate_columns(xy, zs, f);
  for (std::size_t i = 0; i < todo.size(); ++i) std::copy_n(&f[i * zs.size()], zs.size(), values.ptr<float>(todo[i]));
  SlabMesh result;
  result.sampled_voxels = f.size();

  // The band's rim hands over to the keys' known sign. A rim value of the other sign is the fit
  // extrapolating away from its data; it is clamped, so the surface stays inside the band.
  const cv::Mat rim = band_rim(band);
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      if (!rim.at<uchar>(y, x)) continue;
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int n = 0; n < 4; ++n) {
        if (nx[n] < 0 || ny[n] < 0 || nx[n] >= cols || ny[n] >= rows || band.at<uchar>(ny[n], nx[n])) continue;
        const float known = a.at<uchar>(ny[n], nx[n]) ? -1.0f : 1.0f;  // a == b off the band
        float* v = values.ptr<float>(y * cols + x);
        bool clamped = false;
        for (int k = 0; k <= levels; ++k) {
          if (v[k] * known <= 0) v[k] = 0.5f * known, clamped = true;
        }
        result.clamped_rim_pixels += clamped;
        break;
      }
    }
  }

  // The slab as a dense block, one voxel layer past each key, copied into a sparse level set.
  const openvdb::CoordBBox box(openvdb::Coord(-1, -1, -1), openvdb::Coord(cols, rows, levels + 1));
  openvdb::tools::Dense<float, openvdb::tools::LayoutZYX> dense(box, kBackground);
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      const bool in_band = band.at<uchar>(y, x) != 0;
      const float* v = values.ptr<float>(y * cols + x);
      const float below = in_band ? v[0] : (a.at<uchar>(y, x) ? -kBackground : kBackground);
      const float above = in_band ? v[levels] : (b.at<uchar>(y, x) ? -kBackground : kBackground);
      for (int k = -1; k <= levels + 1; ++k) {
        const float value = k <= 0 ? below : k >= levels ? above : (in_band ? v[k] : below);
        dense.setValue(openvdb::Coord(x, y, k), value);
      }
    }
  }
  openvdb::initialize();
  auto grid = openvdb::FloatGrid::create(kBackground);
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  openvdb::tools::copyFromDense(dense, grid->tree(), 0.0f);
  openvdb::tools::deactivate(grid->tree(), -kBackground, 0.0f);
  openvdb::tools::pruneLevelSet(grid->tree());
  auto transform = openvdb::math::Transform::createLinearTransform(1.0);
  transform->postScale(openvdb::Vec3d(1.0, 1.0, dz));  // voxel (i, j, k) at (i, j, k dz)
  grid->setTransform(transform);

  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*grid, points, triangles, quads, 0.0, 0.0);
  auto& mesh = result.mesh;
  mesh.vertices.reserve(points.size());
  for (const auto& p : points) mesh.vertices.push_back({p.x(), p.y(), p.z()});
  mesh.triangles.reserve(triangles.size() + 2 * quads.size());
  for (const auto& t : triangles) mesh.triangles.push_back({t[0], t[1], t[2]});
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return result;
}

}  // namespace celkit::contour
