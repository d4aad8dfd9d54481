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

using Leaf = openvdb::FloatTree::LeafNodeType;
constexpr int kLeaf = static_cast<int>(Leaf::DIM);

// The keys in the slab: binary masks, and the z levels sampled between them.
struct Slab {
  cv::Mat a, b;        // CV_8U 0/255, the aligned keys
  int levels = 1;      // voxel layers between the keys
  double dz = 1;       // their spacing in z
  cv::Mat band;        // CV_8U: where the implicit function is sampled
  cv::Mat values;      // per band pixel (row y * cols + x), its value at each of levels + 1 z
};

// Pixels whose 4-neighbourhood leaves `band`: where the sampled region meets the known region.
cv::Mat band_rim(const cv::Mat& band) {
  cv::Mat eroded;
  cv::erode(band, eroded, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}), {-1, -1}, 1,
            cv::BORDER_CONSTANT, 0);
  return band & ~eroded;
}

// Where the zero set can be: where the keys disagree, band_radius pixels around each key's edge,
// and the caller's extra pixels.
cv::Mat sampling_band(const Slab& slab, int band_radius, const cv::Mat& also_sample) {
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * band_radius + 1, 2 * band_radius + 1});
  cv::Mat edges_a, edges_b;
  cv::morphologyEx(slab.a, edges_a, cv::MORPH_GRADIENT, disc);
  cv::morphologyEx(slab.b, edges_b, cv::MORPH_GRADIENT, disc);
  cv::Mat band = edges_a | edges_b | (slab.a ^ slab.b);
  if (!also_sample.empty()) {
    if (also_sample.size() != slab.a.size()) throw InputError("slab meshing: the extra band differs in size");
    band |= also_sample != 0;
  }
  return band;
}

// The implicit function on every band pixel's column of z levels; returns the evaluations made.
std::size_t evaluate_band(const RbfInterpolant& surface, Slab& slab) {
  const int cols = slab.a.cols;
  slab.values = cv::Mat(slab.a.rows * cols, slab.levels + 1, CV_32F, cv::Scalar(0));
  std::vector<int> todo;
  std::vector<cv::Point2f> xy;
  for (int y = 0; y < slab.a.rows; ++y)
    for (int x = 0; x < cols; ++x)
      if (slab.band.at<uchar>(y, x)) todo.push_back(y * cols + x), xy.emplace_back(static_cast<float>(x), static_cast<float>(y));
  std::vector<double> zs(static_cast<std::size_t>(slab.levels + 1));
  for (int k = 0; k <= slab.levels; ++k) zs[static_cast<std::size_t>(k)] = k * slab.dz;
  std::vector<float> f(todo.size() * zs.size());
  surface.evaluate_columns(xy, zs, f);
  for (std::size_t i = 0; i < todo.size(); ++i) std::copy_n(&f[i * zs.size()], zs.size(), slab.values.ptr<float>(todo[i]));
  return f.size();
}

// The band's rim hands over to the keys' known sign. A rim value of the other sign is the fit
// extrapolating away from its data; it is clamped, so the surface stays inside the band.
// Returns the rim pixels clamped.
std::size_t clamp_band_rim(Slab& slab) {
  const int rows = slab.a.rows, cols = slab.a.cols;
  const cv::Mat rim = band_rim(slab.band);
  std::size_t clamped_pixels = 0;
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      if (!rim.at<uchar>(y, x)) continue;
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int n = 0; n < 4; ++n) {
        if (nx[n] < 0 || ny[n] < 0 || nx[n] >= cols || ny[n] >= rows || slab.band.at<uchar>(ny[n], nx[n])) continue;
        const float known = slab.a.at<uchar>(ny[n], nx[n]) ? -1.0f : 1.0f;  // a == b off the band
        float* v = slab.values.ptr<float>(y * cols + x);
        bool clamped = false;
        for (int k = 0; k <= slab.levels; ++k) {
          if (v[k] * known <= 0) v[k] = 0.5f * known, clamped = true;
        }
        clamped_pixels += clamped;
        break;
      }
    }
  }
  return clamped_pixels;
}

// One leaf's 8x8 footprint at `origin`, 8 z values per pixel: index k = 0 is one voxel below
// key A, k = 1 is key A, k = 1 + levels is key B, and the layers above repeat key B's values.
void fill_leaf(const Slab& slab, const openvdb::Coord& origin, Leaf& leaf) {
  const int rows = slab.a.rows, cols = slab.a.cols;
  for (int ly = 0; ly < kLeaf; ++ly) {
    for (int lx = 0; lx < kLeaf; ++lx) {
      const int x = origin.x() + lx, y = origin.y() + ly;
      const bool in_frame = x >= 0 && y >= 0 && x < cols && y < rows;
      const bool in_band = in_frame && slab.band.at<uchar>(y, x);
      const float* v = in_band ? slab.values.ptr<float>(y * cols + x) : nullptr;
      const float key_a = in_frame && slab.a.at<uchar>(y, x) ? -kBackground : kBackground;
      const float key_b = in_frame && slab.b.at<uchar>(y, x) ? -kBackground : kBackground;
      for (int k = 0; k < kLeaf; ++k) {
        const int level = std::clamp(k - 1, 0, slab.levels);
        const float value = in_band ? v[level] : (k - 1 < slab.levels ? key_a : key_b);
        const openvdb::Index offset = Leaf::coordToOffset(origin.offsetBy(lx, ly, k));
        leaf.setValueOnly(offset, value);
        leaf.setActiveState(offset, in_band);
      }
    }
  }
}

// The sparse level set, written leaf by leaf; the slab fits one leaf layer of z. An 8x8
// footprint off the band, all inside, is one -background tile; all outside, it is left to the
// background; any other footprint is one leaf, filled directly.
openvdb::FloatGrid::Ptr level_set(const Slab& slab) {
  const int rows = slab.a.rows, cols = slab.a.cols;
  openvdb::initialize();
  auto grid = openvdb::FloatGrid::create(kBackground);
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  auto& tree = grid->tree();
  for (int by = -1; by * kLeaf < rows + 1; ++by) {
    for (int bx = -1; bx * kLeaf < cols + 1; ++bx) {
      const cv::Rect block = cv::Rect(bx * kLeaf, by * kLeaf, kLeaf, kLeaf) & cv::Rect(0, 0, cols, rows);
      const openvdb::Coord origin(bx * kLeaf, by * kLeaf, 0);
      if (block.empty()) continue;  // outside the frame: background (outside)
      const bool full = block.width == kLeaf && block.height == kLeaf;
      if (full && cv::countNonZero(slab.band(block)) == 0) {
        const int inside = cv::countNonZero(slab.a(block));
        if (inside == 0) continue;
        if (inside == kLeaf * kLeaf) {
          tree.addTile(1, origin, -kBackground, false);
          continue;
        }
      }
      fill_leaf(slab, origin, *tree.touchLeaf(origin));
    }
  }
  auto transform = openvdb::math::Transform::createLinearTransform(1.0);
  transform->postScale(openvdb::Vec3d(1.0, 1.0, slab.dz));      // voxel (i, j, k) at (i, j, k dz) ...
  transform->postTranslate(openvdb::Vec3d(0.0, 0.0, -slab.dz));  // ... less one layer: key A at z = 0
  grid->setTransform(transform);
  return grid;
}

// Marching cubes (OpenVDB's volumeToMesh) at the zero level, quads split into triangles.
TriangleMesh zero_set_mesh(const openvdb::FloatGrid& grid) {
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(grid, points, triangles, quads, 0.0, 0.0);
  TriangleMesh mesh;
  mesh.vertices.reserve(points.size());
  for (const auto& p : points) mesh.vertices.push_back({p.x(), p.y(), p.z()});
  mesh.triangles.reserve(triangles.size() + 2 * quads.size());
  for (const auto& t : triangles) mesh.triangles.push_back({t[0], t[1], t[2]});
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

}  // namespace

SlabMesh mesh_implicit_slab(const RbfInterpolant& surface, const cv::Mat& inside_a, const cv::Mat& inside_b,
                            double key_spacing, const SlabSampling& sampling, const cv::Mat& also_sample) {
  if (inside_a.size() != inside_b.size()) throw InputError("slab meshing: the two key masks differ in size");
  if (!(key_spacing > 0)) throw InputError("slab meshing: the key spacing must be positive");
  Slab slab;
  slab.a = inside_a != 0, slab.b = inside_b != 0;
  slab.levels = std::clamp(sampling.z_levels, 1, kMaxLevels);
  slab.dz = key_spacing / slab.levels;
  slab.band = sampling_band(slab, sampling.band_radius, also_sample);
  SlabMesh result;
  result.sampled_voxels = evaluate_band(surface, slab);
  result.clamped_rim_pixels = clamp_band_rim(slab);
  result.mesh = zero_set_mesh(*level_set(slab));
  return result;
}

}  // namespace celkit::contour
