#include "demo_robot_checks.h"

#include <gtest/gtest.h>

#include <functional>

#include "sphereguard/common/atomic_file.h"

namespace sg::test {
namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z).toRotationMatrix();
  return t;
}

}  // namespace

urdf::ModelInterfaceSharedPtr parseUrdfFile(const std::filesystem::path& urdf_path) {
  auto model = urdf::parseURDF(readFile(urdf_path));
  EXPECT_NE(model, nullptr) << "urdfdom could not parse " << urdf_path;
  return model;
}

std::map<std::string, Eigen::Isometry3d> linkFrames(const urdf::ModelInterface& model, const JointValues& q) {
  std::map<std::string, Eigen::Isometry3d> frames;
  std::function<void(const urdf::Link&, const Eigen::Isometry3d&)> walk = [&](const urdf::Link& link,
                                                                              const Eigen::Isometry3d& frame) {
    frames[link.name] = frame;
    for (const auto& joint : link.child_joints) {
      Eigen::Isometry3d child = frame * toIsometry(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::REVOLUTE) {
        const auto it = q.find(joint->name);
        const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
        child.rotate(Eigen::AngleAxisd(it == q.end() ? 0.0 : it->second, axis.normalized()));
      }
      walk(*model.getLink(joint->child_link_name), child);
    }
  };
  walk(*model.getRoot(), Eigen::Isometry3d::Identity());
  return frames;
}

std::vector<urdf::JointConstSharedPtr> armJoints(const urdf::ModelInterface& model, const std::string& side) {
  std::vector<urdf::JointConstSharedPtr> joints;
  for (int k = 1; k <= 7; ++k) joints.push_back(model.getJoint(side + "_joint" + std::to_string(k)));
  return joints;
}

std::map<std::string, TriMesh> collisionMeshes(const urdf::ModelInterface& model, const std::filesystem::path& urdf_path) {
  std::map<std::string, TriMesh> meshes;
  for (const auto& [name, link] : model.links_) {
    if (!link->collision) continue;
    const auto* mesh = dynamic_cast<const urdf::Mesh*>(link->collision->geometry.get());
    if (mesh == nullptr) continue;
    meshes[name] = readBinaryStl(readFile(urdf_path.parent_path() / mesh->filename));
  }
  return meshes;
}

std::vector<std::vector<std::string>> armBodies(const std::string& side) {
  std::vector<std::vector<std::string>> bodies;
  for (int k = 1; k <= 7; ++k) bodies.push_back({side + "_link" + std::to_string(k)});
  bodies.back().push_back(side + "_gripper");
  return bodies;
}

TriMesh placedBody(const std::vector<std::string>& links, const std::map<std::string, TriMesh>& meshes,
                   const std::map<std::string, Eigen::Isometry3d>& frames) {
  TriMesh body;
  for (const auto& link : links) {
    const TriMesh part = transformed(meshes.at(link), frames.at(link));
    const int offset = static_cast<int>(body.vertices.size());
    body.vertices.insert(body.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (auto t : part.triangles) body.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return body;
}

std::vector<std::string> armCollisions(const urdf::ModelInterface& model, const std::map<std::string, TriMesh>& meshes,
                                       const JointValues& q, const std::string& side) {
  const auto frames = linkFrames(model, q);
  const auto bodies = armBodies(side);
  std::vector<TriMesh> placed;
  for (const auto& body : bodies) placed.push_back(placedBody(body, meshes, frames));
  std::vector<std::string> hits;
  for (const std::string fixed : {"torso", "head", "base"}) {
    const TriMesh obstacle = placedBody({fixed}, meshes, frames);
    for (size_t k = 1; k < placed.size(); ++k)  // body 0 (link 1) is mounted on the torso
      if (meshesIntersect(placed[k], obstacle)) hits.push_back(bodies[k].front() + "/" + fixed);
  }
  for (size_t i = 0; i < placed.size(); ++i)
    for (size_t j = i + 2; j < placed.size(); ++j)
      if (meshesIntersect(placed[i], placed[j])) hits.push_back(bodies[i].front() + "/" + bodies[j].front());
  return hits;
}

Eigen::AlignedBox3d boundsOf(const TriMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  return box;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace sg::test
