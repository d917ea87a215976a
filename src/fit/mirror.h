#pragma once
// Mirrored arms (DESIGN.md §2.2, issue "Sphere fitting" item 6): find the plane that maps
// one arm's link geometry onto the other's at the zero pose, and carry spheres across it.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/geometry/mesh_shape.h"

namespace sg::fit {

// One link of each arm, paired by position along the chains.
struct MirrorPair {
  const geometry::MeshShape* from = nullptr;     // geometry in its link frame
  const geometry::MeshShape* to = nullptr;
  Eigen::Isometry3d from_pose = Eigen::Isometry3d::Identity();  // root ← link at the zero pose
  Eigen::Isometry3d to_pose = Eigen::Isometry3d::Identity();
};

struct MirrorPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  // unit, root frame
  double offset = 0;                                   // plane: normal·x = offset
  double residual = 0;  // [m] largest distance of a mirrored vertex to the other link's surface (both ways)

  Eigen::Vector3d reflect(const Eigen::Vector3d& x) const { return x - 2.0 * (normal.dot(x) - offset) * normal; }
};

// Fits the plane to the pairs' centroids and measures how well it maps the geometry.
MirrorPlane detectMirrorPlane(const std::vector<MirrorPair>& pairs);

// Spheres of pair.from (in its link frame) carried to pair.to's link frame.
std::vector<Sphere> mirrorSpheres(const std::vector<Sphere>& spheres, const MirrorPair& pair, const MirrorPlane& plane);

}  // namespace sg::fit
