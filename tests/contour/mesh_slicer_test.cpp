// Slicing a mesh at z (Sec. 4.2, CGAL's Polygon_mesh_slicer) on meshes with exact slices: a
// sheared box cut at mid-height is a square shifted by half the shear; a plane that misses the
// mesh gives nothing; an open mesh is refused.
#include <celkit/contour/mesh_slicer.h>

#include <cmath>

#include <gtest/gtest.h>

#include <celkit/core/error.h>

namespace celkit::contour {
namespace {

// The box [0, 10]^2 x [0, 2] with its top moved by `shear` in x, outward-facing triangles.
TriangleMesh sheared_box(double shear, bool with_sides = true) {
  TriangleMesh m;
  for (double z : {0.0, 2.0})
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}, {0.0, 10.0}})
      m.vertices.push_back({x + (z > 0 ? shear : 0.0), y, z});
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4}, {2, 3, 7}, {2, 7, 6}};
  if (with_sides) {
    for (const std::array<std::uint32_t, 3> t : {std::array<std::uint32_t, 3>{1, 2, 6}, {1, 6, 5}, {3, 0, 4}, {3, 4, 7}})
      m.triangles.push_back(t);
  }
  return m;
}

double signed_area(const Polygon& p) {
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const cv::Point2d& a = p[i];
    const cv::Point2d& b = p[(i + 1) % p.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice;
}

TEST(MeshSlicer, AShearedBoxCutAtMidHeightIsTheSquareShiftedByHalfTheShear) {
  const MeshSlicer slicer(sheared_box(4.0));
  const std::vector<Polygon> slice = slicer.slice(1.0);
  ASSERT_EQ(slice.size(), 1u);
  EXPECT_NEAR(std::abs(signed_area(slice[0])), 100.0, 1e-9);
  for (const cv::Point2d& p : slice[0]) {
    EXPECT_GE(p.x, 2.0 - 1e-9);
    EXPECT_LE(p.x, 12.0 + 1e-9);
    EXPECT_GE(p.y, -1e-9);
    EXPECT_LE(p.y, 10.0 + 1e-9);
    const bool on_edge = std::abs(p.x - 2) < 1e-9 || std::abs(p.x - 12) < 1e-9 || std::abs(p.y) < 1e-9 ||
                         std::abs(p.y - 10) < 1e-9;
    EXPECT_TRUE(on_edge) << p.x << ", " << p.y;
  }
  // One mesh serves every z: a quarter of the way up, the shift is a quarter of the shear.
  const std::vector<Polygon> low = slicer.slice(0.5);
  ASSERT_EQ(low.size(), 1u);
  double xmin = 1e9;
  for (const cv::Point2d& p : low[0]) xmin = std::min(xmin, p.x);
  EXPECT_NEAR(xmin, 1.0, 1e-9);
}

TEST(MeshSlicer, APlaneMissingTheMeshGivesNothing) {
  const MeshSlicer slicer(sheared_box(0.0));
  EXPECT_TRUE(slicer.slice(3.0).empty());
  EXPECT_TRUE(slicer.slice(-1.0).empty());
  EXPECT_TRUE(MeshSlicer(TriangleMesh{}).slice(1.0).empty());
}

TEST(MeshSlicer, AnOpenMeshGivesAnOpenSliceAndIsRefused) {
  const MeshSlicer slicer(sheared_box(0.0, false));  // two side walls missing
  EXPECT_THROW(slicer.slice(1.0), NumericError);
}

}  // namespace
}  // namespace celkit::contour
