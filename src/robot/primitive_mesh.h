#pragma once
// Triangle meshes of the URDF primitives (box, cylinder, sphere), centred on the element
// frame as URDF defines them (cylinder axis = z). All are closed and outward-oriented.
//
// The curved primitives CIRCUMSCRIBE the true shape: every face plane is at least the
// primitive's radius from the axis/centre, so the polyhedron contains the exact cylinder or
// sphere. Whatever covers the tessellation (a sphere set fitted to it) therefore also covers
// the real primitive — a conservative model never loses the few millimetres an inscribed
// tessellation would cut off. The box is exact.
#include "sphereguard/robot/mesh.h"

namespace sg::robot {

// Segments of the cylinder polygon. 48 keeps the circumscribed polygon within
// r·(1/cos(pi/48) − 1) ≈ 0.2% of r of the true surface.
inline constexpr int kCylinderSegments = 48;
// Subdivision levels of the geodesic sphere (20·4^k faces: 3 → 1280 faces, ≈ 0.3% excess).
inline constexpr int kSphereSubdivisions = 3;

Mesh boxMesh(const Eigen::Vector3d& size);
// Polygon vertices at radius r / cos(pi/N): the polygon's edges are tangent to the circle.
Mesh cylinderMesh(double radius, double length, int segments = kCylinderSegments);
// Geodesic (subdivided icosahedron) sphere, scaled so its smallest face-plane distance
// from the centre equals `radius`.
Mesh sphereMesh(double radius, int subdivisions = kSphereSubdivisions);

}  // namespace sg::robot
