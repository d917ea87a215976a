#pragma once
// Turns a triangle soup as it comes out of STL/OBJ/DAE files into an indexed surface that the
// inside tests can trust: shared vertices, no degenerate or doubled faces, consistent outward
// orientation per shell, and an honest verdict on whether it bounds a volume.
#include <string>
#include <vector>

#include "sphereguard/geometry/mesh_shape.h"
#include "sphereguard/geometry/triangle_mesh.h"

namespace sg::geometry {

struct RepairedMesh {
  TriangleMesh mesh;
  RepairReport report;
  std::vector<int> shell_of_triangle;  // connected component of each triangle of mesh
  std::vector<bool> shell_closed;      // per shell: closed, consistently oriented 2-manifold
};

// Throws sg::Error(Geometry, name, "", ...) for an empty mesh, non-finite coordinates or an
// out-of-range index. Vertices closer than merge_tolerance are merged.
RepairedMesh repairMesh(const TriangleMesh& input, double merge_tolerance, const std::string& name);

}  // namespace sg::geometry
