#pragma once
// The whole robot as a scene: the rigid bodies (a moving link with the links fixed to it),
// posed by forward kinematics over the URDF tree at given joint values, with the spheres
// of each body placed in the world.
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/report/renderer.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::report {

// Root-frame pose of every link for the given joint values (by joint name; joints not
// named are at 0).
std::map<std::string, Eigen::Isometry3d> linkPoses(const robot::RobotModel& robot,
                                                   const std::map<std::string, double>& joint_values = {});

// One mesh per rigid body of the robot, built once and shared by every picture of it.
class RobotBodies {
 public:
  RobotBodies(const robot::RobotModel& robot, robot::GeometryKind kind);
  struct Body {
    std::string link;    // the moving link (frame of the mesh)
    robot::Mesh mesh;    // rigidBodyMesh(link) in that frame
  };
  const std::vector<Body>& bodies() const { return bodies_; }
  const robot::RobotModel& robot() const { return *robot_; }

  // Meshes at `poses` (root frame), coloured by body; spheres of `spheres` placed on them.
  Scene scene(const std::map<std::string, Eigen::Isometry3d>& poses, const fit::SphereSet* spheres,
              double sphere_alpha = 0.16) const;

 private:
  const robot::RobotModel* robot_;
  std::vector<Body> bodies_;
};

}  // namespace sg::report
