#pragma once
// Closing an open surface by filling its holes, for meshes that are closed but for a few
// missing patches (an open bottom, a cut-away mounting face): vendor collision and visual
// meshes often are. A watertight result lets the inside tests use the link's own shape
// instead of its convex hull, which over concave links is far larger than the link.
#include <string>

#include "sphereguard/geometry/triangle_mesh.h"

namespace sg::geometry {

struct HoleFilling {
  TriangleMesh mesh;           // input plus one triangulated patch per hole (orientation not fixed)
  int holes = 0;               // boundary loops filled
  double patch_area = 0;       // [m²] total area of the patches
  std::string failure;         // why nothing was filled; empty on success
};

// Fills every boundary loop of an indexed mesh (vertices shared, as repairMesh leaves them)
// with a minimal-area triangulation (CGAL triangulate_hole_polyline). Fails, returning the
// reason, when an edge is shared by more than two faces, a boundary vertex lies on more than
// one loop, a loop is longer than max_loop_vertices, or a patch cannot be triangulated.
// Whether the result is watertight is for repairMesh to judge.
HoleFilling fillHoles(const TriangleMesh& mesh, size_t max_loop_vertices = 2000);

}  // namespace sg::geometry
