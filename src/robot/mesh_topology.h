#pragma once
// Whether a triangle mesh is a closed, consistently oriented surface, and its volume: what
// `inspect` reports per link and what tells the fitter whether inside tests are meaningful.
// No CGAL here on purpose: the robot layer must answer this for every mesh it loads.
#include "sphereguard/robot/mesh.h"

namespace sg::robot {

struct MeshTopology {
  int vertices = 0;              // after merging vertices at the same position
  int triangles = 0;             // non-degenerate triangles after merging
  int degenerate_triangles = 0;  // triangles with two equal corners after merging (ignored)
  int boundary_edges = 0;        // edges used by one triangle only (holes)
  int non_manifold_edges = 0;    // edges used by three or more triangles
  int misoriented_edges = 0;     // edges whose two triangles run the same way round
  // Every edge shared by exactly two triangles that traverse it in opposite directions.
  bool closed() const { return triangles > 0 && boundary_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0; }
  double signed_volume = 0;      // divergence theorem; meaningful only when closed()
};

// Vertices closer than `weld_tolerance` (metres, on a grid of that size) count as one, so
// meshes stored as triangle soups (STL) are judged by their shape, not their indexing.
MeshTopology analyzeTopology(const Mesh& mesh, double weld_tolerance = 1e-9);

// Sum of signed tetrahedron volumes (origin, a, b, c): the enclosed volume when the mesh is
// closed and outward-oriented, negative when it is inside out.
double signedVolume(const Mesh& mesh);

}  // namespace sg::robot
