#include <celkit/contour/implicit_mesh.h>

#include <algorithm>

#include <opencv2/imgproc.hpp>
#include <openvdb/openvdb.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <celkit/core/error.h>

namespace celkit::contour {
namespace {

constexpr float kBackground = 3.0f;  // |value| stored where the sign alone is known
constexpr int kMaxLevels = 6;  // key A, the levels and one layer below fit a leaf's 8 z values

// Pixels whose 4-neighbourhood leaves `band`: where the sampled region meets the known region.
cv::Mat band_rim(const cv::Mat& band) {
  cv::Mat eroded;
  cv::erode(band, eroded, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}), {-1, -1}, 1,
            cv::BORDER_CONSTANT, 0);
  return band & ~eroded;
}

}  // namespace

SlabMesh mesh_implicit_slab(const RbfInterpolant& surface, const cv::Mat& inside_a, const cv::Mat& inside_b,
                            const SlabSampling& sampling, const cv::Mat& also_sample) {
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
  if (!also_sample.empty()) {
    if (also_sample.size() != a.size()) throw InputError("slab meshing: the extra band differs in size");
    band |= also_sample != 0;
  }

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

  // The sparse level set, written leaf by leaf. The slab fits one leaf layer of z: index k = 0
  // is one voxel below key A, k = 1 is key A, k = 1 + levels is key B, and the layers above
  // repeat key B's values. An 8x8 footprint off the band, all inside, is one -background tile;
  // all outside, it is left to the background; any other footprint is one leaf, filled directly.
  openvdb::initialize();
  auto grid = openvdb::FloatGrid::create(kBackground);
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  auto& tree = grid->tree();
  using Leaf = openvdb::FloatTree::LeafNodeType;
  constexpr int kLeaf = static_cast<int>(Leaf::DIM);
  for (int by = -1; by * kLeaf < rows + 1; ++by) {
    for (int bx = -1; bx * kLeaf < cols + 1; ++bx) {
      const cv::Rect block = cv::Rect(bx * kLeaf, by * kLeaf, kLeaf, kLeaf) & cv::Rect(0, 0, cols, rows);
      const openvdb::Coord origin(bx * kLeaf, by * kLeaf, 0);
      if (block.empty()) continue;  // outside the frame: background (outside)
      const bool full = block.width == kLeaf && block.height == kLeaf;
      if (full && cv::countNonZero(band(block)) == 0) {
        const int inside = cv::countNonZero(a(block));
        if (inside == 0) continue;
        if (inside == kLeaf * kLeaf) {
          tree.addTile(1, origin, -kBackground, false);
          continue;
        }
      }
      Leaf* leaf = tree.touchLeaf(origin);
      for (int ly = 0; ly < kLeaf; ++ly) {
        for (int lx = 0; lx < kLeaf; ++lx) {
          const int x = bx * kLeaf + lx, y = by * kLeaf + ly;
          const bool in_frame = x >= 0 && y >= 0 && x < cols && y < rows;
          const bool in_band = in_frame && band.at<uchar>(y, x);
          const float* v = in_band ? values.ptr<float>(y * cols + x) : nullptr;
          const float key_a = in_frame && a.at<uchar>(y, x) ? -kBackground : kBackground;
          const float key_b = in_frame && b.at<uchar>(y, x) ? -kBackground : kBackground;
          for (int k = 0; k < kLeaf; ++k) {
            const int level = std::clamp(k - 1, 0, levels);
            const float value = in_band ? v[level] : (k - 1 < levels ? key_a : key_b);
            const openvdb::Index offset = Leaf::coordToOffset(origin.offsetBy(lx, ly, k));
            leaf->setValueOnly(offset, value);
            leaf->setActiveState(offset, in_band);
          }
        }
      }
    }
  }
  auto transform = openvdb::math::Transform::createLinearTransform(1.0);
  transform->postScale(openvdb::Vec3d(1.0, 1.0, dz));      // voxel (i, j, k) at (i, j, k dz) ...
  transform->postTranslate(openvdb::Vec3d(0.0, 0.0, -dz));  // ... less one layer: key A at z = 0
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
