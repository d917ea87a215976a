#include "sphereguard/sim/coarse_sphere_model.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "sphereguard/common/error.h"

namespace sg::sim {

std::vector<config::ControlSphere> enclosingSliceSpheres(const robot::Mesh& mesh, int count) {
  const size_t nv = mesh.vertices.size();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) mean += v;
  mean /= static_cast<double>(nv);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& v : mesh.vertices) covariance += (v - mean) * (v - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d axis = eigen.eigenvectors().col(2);  // largest eigenvalue last
  double lo = 1e300, hi = -1e300;
  for (const auto& v : mesh.vertices) {
    lo = std::min(lo, axis.dot(v));
    hi = std::max(hi, axis.dot(v));
  }
  const double length = std::max(hi - lo, 1e-9);
  std::vector<std::vector<int>> slice_vertices(static_cast<size_t>(count));
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d centroid = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    const int slice = std::clamp(static_cast<int>((axis.dot(centroid) - lo) / length * count), 0, count - 1);
    for (int k = 0; k < 3; ++k) slice_vertices[static_cast<size_t>(slice)].push_back(t[k]);
  }
  std::vector<config::ControlSphere> out;
  for (const auto& ids : slice_vertices) {
    if (ids.empty()) continue;
    Eigen::AlignedBox3d box;
    for (int id : ids) box.extend(mesh.vertices[static_cast<size_t>(id)]);
    config::ControlSphere sphere;
    sphere.center = box.center();
    for (int id : ids) sphere.radius = std::max(sphere.radius, (mesh.vertices[static_cast<size_t>(id)] - sphere.center).norm());
    sphere.radius = std::max(sphere.radius * (1 + 1e-9), 1e-4);
    out.push_back(sphere);
  }
  return out;
}

config::ControlDocument coarseSphereModel(const robot::RobotModel& robot, const std::vector<robot::ArmSpec>& arms,
                                          robot::GeometryKind kind, int spheres_per_link, double rho) {
  if (spheres_per_link < 1) throw Error(ErrorKind::Usage, "coarse sphere model: spheres per link must be >= 1");
  config::ControlDocument model;
  model.robot_name = robot.name();
  model.urdf = robot.urdfPath().string();
  model.geometry = robot::geometryKindName(kind);
  model.controller.rho = rho;
  for (const auto& spec : arms) {
    config::ArmModel arm;
    arm.name = spec.name;
    arm.tool_frame = spec.tool;
    arm.chain = robot.chain(spec.base, spec.tip, spec.tool);
    for (int k = 1; k <= arm.chain.dof(); ++k) {
      const std::string& link = arm.chain.joints()[static_cast<size_t>(k) - 1].link;
      const robot::Mesh mesh = robot.rigidBodyMesh(link, kind);
      if (mesh.empty()) continue;
      for (auto sphere : enclosingSliceSpheres(mesh, spheres_per_link)) {
        sphere.link = link;
        sphere.frame = k;
        sphere.margin = rho / 2;
        arm.spheres.push_back(sphere);
      }
    }
    model.arms.push_back(std::move(arm));
  }
  return model;
}

}  // namespace sg::sim
