#pragma once
// A triangle mesh as plain arrays: what meshing produces and slicing consumes.
#include <array>
#include <cstdint>
#include <vector>

namespace celkit::contour {

struct TriangleMesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

}  // namespace celkit::contour
