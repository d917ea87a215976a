#pragma once
// Links that are the same mesh in another place: the two fingers of a gripper, the links of
// two identical arms. One fit serves both (moved by the transform), so the fitter finds such
// pairs before it fits.
#include <optional>

#include <Eigen/Geometry>

#include "sphereguard/geometry/triangle_mesh.h"

namespace sg::fit {

// The rigid motion T (a rotation, no reflection, and a translation) with to.vertices[i] ≈
// T · from.vertices[i] for every i, when the two meshes have the same triangles (index by
// index) and no vertex is off by more than `tolerance` [m]; nullopt otherwise.
std::optional<Eigen::Isometry3d> congruentTransform(const geometry::TriangleMesh& from, const geometry::TriangleMesh& to,
                                                    double tolerance);

}  // namespace sg::fit
