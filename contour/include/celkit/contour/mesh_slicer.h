#pragma once
// Slicing the fitted surface's mesh with the plane z = t (de Juan & Bodenheimer Sec. 4.2: "the
// mesh is sliced in the middle to create the inbetween contour"), with CGAL's
// Polygon_mesh_slicer. The mesh and its AABB tree are built once; each slice is then a query,
// so one mesh serves every t.
#include <memory>
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/contour/triangle_mesh.h>

namespace celkit::contour {

using Polygon = std::vector<cv::Point2d>;  // closed: the last point joins the first

class MeshSlicer {
 public:
  // Throws NumericError if the triangles cannot be made into a consistent polygon mesh.
  explicit MeshSlicer(const TriangleMesh& mesh);
  ~MeshSlicer();
  MeshSlicer(MeshSlicer&&) noexcept;
  MeshSlicer& operator=(MeshSlicer&&) noexcept;

  // The closed polylines where the plane z meets the mesh, projected to (x, y).
  std::vector<Polygon> slice(double z) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace celkit::contour
