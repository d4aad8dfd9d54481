#include <celkit/contour/mesh_slicer.h>

#include <array>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>

#include <celkit/core/error.h>

namespace celkit::contour {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Slicer = CGAL::Polygon_mesh_slicer<Mesh, Kernel>;
namespace PMP = CGAL::Polygon_mesh_processing;

}  // namespace

struct MeshSlicer::Impl {
  Mesh mesh;
  std::unique_ptr<Slicer> slicer;
};

MeshSlicer::MeshSlicer(const TriangleMesh& triangles) : impl_(std::make_unique<Impl>()) {
  std::vector<Kernel::Point_3> points;
  points.reserve(triangles.vertices.size());
  for (const auto& v : triangles.vertices) points.emplace_back(v[0], v[1], v[2]);
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(triangles.triangles.size());
  for (const auto& t : triangles.triangles) {
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) faces.push_back({t[0], t[1], t[2]});
  }
  // OpenVDB's marching cubes gives a manifold mesh with shared vertices (it splits a voxel's
  // vertex where the surface passes it twice), so the soup becomes a halfedge mesh directly;
  // CGAL's soup check and orientation would cost more than meshing. A broken mesh would show
  // as an open slice, which slice() refuses.
  PMP::polygon_soup_to_polygon_mesh(points, faces, impl_->mesh);
  impl_->slicer = std::make_unique<Slicer>(impl_->mesh);
}

MeshSlicer::~MeshSlicer() = default;
MeshSlicer::MeshSlicer(MeshSlicer&&) noexcept = default;
MeshSlicer& MeshSlicer::operator=(MeshSlicer&&) noexcept = default;

std::vector<Polygon> MeshSlicer::slice(double z) const {
  std::vector<std::vector<Kernel::Point_3>> polylines;
  if (impl_->mesh.is_empty()) return {};
  (*impl_->slicer)(Kernel::Plane_3(0, 0, 1, -z), std::back_inserter(polylines));
  std::vector<Polygon> polygons;
  for (const auto& line : polylines) {
    Polygon polygon;
    polygon.reserve(line.size());
    for (const auto& p : line) polygon.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
    if (polygon.size() < 2 || polygon.front() != polygon.back()) {
      throw NumericError("mesh slicing: the slice at z = " + std::to_string(z) + " is not closed (broken mesh)");
    }
    polygon.pop_back();
    if (polygon.size() >= 3) polygons.push_back(std::move(polygon));
  }
  return polygons;
}

}  // namespace celkit::contour
