#pragma once
// A link's solid: the repaired mesh, inside tests, distances and sampling. CGAL stays in the
// .cpp (pimpl) so that users of this header do not compile it.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sphereguard/geometry/triangle_mesh.h"

namespace sg::geometry {

// What build() had to do to the input to make it usable.
struct RepairReport {
  int merged_vertices = 0;          // vertices that coincided (within tolerance) with another
  int removed_degenerate = 0;       // zero-area triangles, or ones with a repeated index
  int removed_duplicate_faces = 0;  // repeats of a face; both faces of an oppositely oriented pair
  bool reoriented = false;          // some faces were flipped to make the orientation consistent/outward
  bool closed = false;              // the repaired surface is a closed 2-manifold
  bool used_convex_hull = false;    // inside tests use the convex hull (surface not closed, not fillable)
  int filled_holes = 0;             // > 0: the input was open; these holes were filled to close it
  double filled_area = 0;           // [m²] area of the patches that filled them
  int shells = 0;                   // connected components of the repaired surface
  std::string note;                 // human-readable summary of anything unusual
};

// Immutable after build(); every const method is safe to call from several threads at once.
class MeshShape {
 public:
  // Repairs the mesh (merges duplicate vertices within 1e-9 of the bounding-box diagonal,
  // drops degenerate and duplicate faces, orients consistently and outward), detects
  // closedness; if not closed, fills its holes (hole_filling.h) and, when that makes it
  // watertight, goes on with the filled surface; otherwise uses the convex hull as the solid
  // for inside tests. The report and its note say which. Throws sg::Error(Geometry, name, "", ...) for empty, NaN or
  // zero-volume input.
  static MeshShape build(const TriangleMesh& mesh, const std::string& name);

  MeshShape(MeshShape&&) noexcept;
  MeshShape& operator=(MeshShape&&) noexcept;
  ~MeshShape();

  const std::string& name() const;
  const RepairReport& repair() const;
  bool closed() const;                  // surface() is a closed 2-manifold (as given, or after filling)
  // How the solid was obtained, for metrics: "closed", "holes filled" or "convex hull".
  const char* solidKind() const;
  const TriangleMesh& surface() const;  // repaired input surface, holes filled (what must be covered)
  const TriangleMesh& solid() const;    // closed surface of the solid (surface() or its convex hull)
  double volume() const;                // of solid()
  double area() const;                  // of surface()
  Eigen::AlignedBox3d bounds() const;   // of solid() (equals that of surface())

  bool inside(const Eigen::Vector3d& p) const;                // p in solid() (boundary counts as inside)
  double distanceToSurface(const Eigen::Vector3d& p) const;   // unsigned distance to surface()
  Eigen::Vector3d closestPoint(const Eigen::Vector3d& p) const;  // closest point on surface()
  // Distance to solid()'s boundary, negative inside. Outside it is exact; inside a solid made of
  // overlapping shells it is the distance to the nearest shell wall, which may lie inside the union.
  double signedDistance(const Eigen::Vector3d& p) const;
  // signedDistance(p), and in `gradient` the unit direction in which it grows fastest (away
  // from the nearest boundary point outside, towards it inside; zero on the boundary).
  double signedDistance(const Eigen::Vector3d& p, Eigen::Vector3d& gradient) const;

  // Area-uniform samples on surface(), deterministic for a seed.
  std::vector<Eigen::Vector3d> sampleSurface(size_t count, uint64_t seed) const;
  // Same samples as sampleSurface(count, seed), with the outward unit normal of each sample's face.
  std::vector<Eigen::Vector3d> sampleSurface(size_t count, uint64_t seed,
                                             std::vector<Eigen::Vector3d>& normals) const;
  // Uniform samples inside solid() (rejection in the bounding box).
  std::vector<Eigen::Vector3d> sampleInterior(size_t count, uint64_t seed) const;
  // Uniform samples outside solid() within the bounds grown by `padding` on every side.
  std::vector<Eigen::Vector3d> sampleExterior(size_t count, double padding, uint64_t seed) const;

  // Principal axis of the solid (PCA of its volume, overlapping shells counted once each):
  // (centroid, unit axis of largest extent).
  std::pair<Eigen::Vector3d, Eigen::Vector3d> principalAxis() const;

 private:
  struct Impl;
  explicit MeshShape(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Volume of a sphere union, and its parts inside and outside a solid, estimated on a
// deterministic stratified point set of `samples` points covering the union's bounding box.
// Used for volume_ratio and excess_ratio (DESIGN.md §2.2).
struct UnionVolume {
  double union_volume = 0;
  double inside_volume = 0;
  double outside_volume = 0;
};
UnionVolume sphereUnionVolume(const MeshShape& shape, const std::vector<Eigen::Vector3d>& centers,
                              const std::vector<double>& radii, size_t samples, uint64_t seed);

// inside() for many points at once (1 = inside), faster than calling inside() per point.
std::vector<uint8_t> insideMany(const MeshShape& shape, const std::vector<Eigen::Vector3d>& points);

}  // namespace sg::geometry
