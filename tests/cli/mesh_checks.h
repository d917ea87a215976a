#pragma once
// Independent checks of triangle meshes for the demo-robot tests: a binary STL reader that
// welds vertices by exact coordinates, topology (closed, manifold, consistently oriented),
// signed volume, self-intersection and mesh-mesh intersection by edge/triangle crossings.
// Nothing here uses the generator's code, so the tests can catch its mistakes.
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace sg::test {

struct TriMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Parses binary STL bytes; vertices with bit-identical coordinates become one vertex.
// Fails the current test (and returns an empty mesh) when the bytes are not binary STL.
TriMesh readBinaryStl(const std::string& bytes);

struct Topology {
  int edges = 0;
  int edges_not_shared_by_two = 0;  // boundary or non-manifold edges
  int edges_same_direction = 0;     // shared by two triangles that run it the same way
  int vertices_not_a_single_fan = 0;
  int degenerate_triangles = 0;     // repeated vertex or zero area
};
Topology topology(const TriMesh& mesh);

double signedVolume(const TriMesh& mesh);
double longestEdge(const TriMesh& mesh);

// Pairs (edge, triangle) that cross where the triangle has no vertex of the edge.
int selfIntersections(const TriMesh& mesh);

// Do the two closed meshes (already in one frame) overlap: surfaces cross or one inside?
bool meshesIntersect(const TriMesh& a, const TriMesh& b);

// Smallest distance between the surfaces of two meshes that do not intersect (exact:
// vertex-triangle and edge-edge pairs, pruned by bounding boxes).
double surfaceDistance(const TriMesh& a, const TriMesh& b);

TriMesh transformed(const TriMesh& mesh, const Eigen::Isometry3d& transform);

}  // namespace sg::test
