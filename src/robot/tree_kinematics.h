#pragma once
// Forward kinematics of a whole URDF tree: the pose of every link in the root frame for one
// value per movable joint. The ignored-pair sampling of the model builder uses it; the arms'
// chains (kinematics/chain.h) are what the runtime uses.
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "sphereguard/robot/robot_model.h"

namespace sg::robot {

class TreeKinematics {
 public:
  // Keeps a reference to `robot`, which must outlive this object.
  explicit TreeKinematics(const RobotModel& robot);

  // The movable joints in the order `poses` takes their values.
  const std::vector<const Joint*>& movableJoints() const { return movable_; }
  // Index of `link` in the poses (the robot's link order); throws std::out_of_range when absent.
  size_t indexOf(const std::string& link) const { return link_index_.at(link); }

  // Every link's pose (root frame) with the movable joints at `q` (movableJoints() order).
  void poses(const std::vector<double>& q, std::vector<Eigen::Isometry3d>& out) const;

 private:
  struct Step {
    const Joint* joint = nullptr;  // the link's parent joint (none for the root)
    int parent = -1;               // the parent link's index
    int variable = -1;             // index into q when the joint moves
  };
  std::map<std::string, size_t> link_index_;
  std::vector<Step> steps_;
  std::vector<const Joint*> movable_;
};

}  // namespace sg::robot
