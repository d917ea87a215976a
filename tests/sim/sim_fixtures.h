#pragma once
// Small hand-built robots and meshes for the simulation tests.
#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/kinematics/chain.h"
#include "sphereguard/robot/mesh.h"

namespace sg::test {

// Closed axis-aligned box, centered at `center`, outward triangles.
inline robot::Mesh boxMesh(const Eigen::Vector3d& half, const Eigen::Vector3d& center = Eigen::Vector3d::Zero()) {
  robot::Mesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices.push_back(center + Eigen::Vector3d((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                                     (i & 4) ? half.z() : -half.z()));
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    mesh.triangles.emplace_back(f[0], f[1], f[2]);
    mesh.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return mesh;
}

// UV sphere with every vertex on the sphere of `radius`.
inline robot::Mesh sphereMesh(double radius, int rings = 24, int segments = 48) {
  robot::Mesh mesh;
  mesh.vertices.push_back({0, 0, radius});
  for (int r = 1; r < rings; ++r) {
    const double theta = M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * M_PI * s / segments;
      mesh.vertices.push_back(radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                       std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  }
  mesh.vertices.push_back({0, 0, -radius});
  const int south = static_cast<int>(mesh.vertices.size()) - 1;
  auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) mesh.triangles.emplace_back(0, ring(1, s), ring(1, s + 1));
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      mesh.triangles.emplace_back(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1));
      mesh.triangles.emplace_back(ring(r, s), ring(r + 1, s + 1), ring(r, s + 1));
    }
  for (int s = 0; s < segments; ++s) mesh.triangles.emplace_back(south, ring(rings - 1, s + 1), ring(rings - 1, s));
  return mesh;
}

inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

// A 7-DOF arm standing on `mount` (z up), joints alternating z and y axes, 0.85 m reach.
inline config::ArmModel makeTestArm(const std::string& name, const Eigen::Vector3d& mount, double sphere_radius = 0.05) {
  const double lengths[7] = {0.10, 0.15, 0.15, 0.15, 0.15, 0.10, 0.05};
  std::vector<kin::ChainJoint> joints;
  for (int k = 0; k < 7; ++k) {
    kin::ChainJoint j;
    j.name = name + "_j" + std::to_string(k + 1);
    j.origin = translation(0, 0, k == 0 ? 0.1 : lengths[k - 1]);
    j.axis = k % 2 == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    j.lower = -2.9;
    j.upper = 2.9;
    j.max_velocity = 2.0;
    j.link = name + "_link" + std::to_string(k + 1);
    joints.push_back(j);
  }
  config::ArmModel arm;
  arm.name = name;
  arm.chain = kin::Chain(name + "_base", translation(mount.x(), mount.y(), mount.z()), joints, name + "_link7",
                         translation(0, 0, 0.1));
  for (int k = 1; k <= 7; ++k) {
    config::ControlSphere s;
    s.link = joints[static_cast<size_t>(k) - 1].link;
    s.frame = k;
    s.center = Eigen::Vector3d(0, 0, 0.5 * (k < 7 ? lengths[k - 1] : 0.1));
    s.radius = sphere_radius;
    s.margin = 0.025;
    arm.spheres.push_back(s);
  }
  return arm;
}

inline config::ControlModel makeTestModel(double separation) {
  config::ControlModel model;
  model.robot_name = "test_two_arm";
  model.arms.push_back(makeTestArm("left", {0, separation / 2, 0}));
  model.arms.push_back(makeTestArm("right", {0, -separation / 2, 0}));
  return model;
}

}  // namespace sg::test
