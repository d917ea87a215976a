#pragma once
// Ground truth for the simulation: the exact minimum distance between the two arms' real
// link meshes (FCL, one OBBRSS bounding-volume hierarchy per rigid body, built once). A run
// is judged on the robot's geometry, never on its own spheres. A one-arm robot (its model's
// second arm the placeholder, config::isPlaceholderArm) is judged against itself: the arm's
// links against the static body (the body links and its own base) and against its own
// links two joints apart or more, less the link pairs its control model ignores as touching
// by construction (adjacent, always, default, user; the pairs ignored as "never" near are
// still checked). The meshes are surfaces:
// a body wholly inside another without crossing its surface reads as apart, which the
// simulation cannot reach at its speeds without first crossing (and reporting) a surface.
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/kinematics/chain.h"
#include "sphereguard/robot/mesh.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::sim {

struct MeshDistance {
  double distance = 0;     // [m] surface distance; 0 when the meshes touch or intersect
  bool collision = false;  // distance <= 0
  int arm_a = -1, frame_a = -1;  // the closest pair: arm index (kStaticBody) and chain frame of each body
  int arm_b = -1, frame_b = -1;
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();  // closest points, root frame
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();
};

inline constexpr int kStaticBody = -1;

// One rigid body of an arm: the mesh that moves with chain frame `frame` (arm 0 or 1), or a
// body that never moves (arm kStaticBody).
struct ArmBody {
  int arm = 0;
  int frame = 0;
  std::string link;
  robot::Mesh mesh;        // in the link's coordinates
  // Arm body: frame → link (identity for a chain frame's own link, the offset of a link that
  // hangs from it). Static body: root → link.
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
};

class MeshGroundTruth {
 public:
  // Two arms: one body per moving frame (1..dof) of each, from robot.rigidBodyMesh(link,
  // kind), and one per link that hangs from such a frame (fingers, at joint value 0: the
  // model's attached links); frames without geometry are skipped. The arms' base links are
  // left out: they do not move and a shared torso would always "touch" itself. One arm: the
  // same bodies of the arm, and as static bodies the model's body links (or the arm's base
  // link when it has none).
  MeshGroundTruth(const robot::RobotModel& robot, const config::ControlModel& model, robot::GeometryKind kind);
  // Bodies given directly (tests, other robots): every arm-0 × arm-1 pair.
  explicit MeshGroundTruth(std::vector<ArmBody> bodies);
  ~MeshGroundTruth();
  MeshGroundTruth(MeshGroundTruth&&) noexcept;
  MeshGroundTruth& operator=(MeshGroundTruth&&) noexcept;

  // Minimum distance over every checked body pair (above) at the given poses. Exact:
  // pairs are visited in order of a bounding-sphere lower bound and only skipped when that
  // bound already exceeds the best distance found. Thread-safe (const, no shared state).
  // With a finite `cutoff` only distances below it are sought (pairs and bounding volumes
  // farther than it are pruned): the result is exact when below the cutoff, and +inf (no
  // closest pair) when the distance is at least the cutoff. A cutoff > 0 still detects
  // every contact.
  MeshDistance minimumDistance(const kin::ChainPose& arm0, const kin::ChainPose& arm1,
                               double cutoff = std::numeric_limits<double>::infinity()) const;

  // A lower bound of minimumDistance from the bodies' enclosing spheres (no FCL query):
  // cheap enough to compute every tick and decide which ticks need the exact distance.
  double lowerBound(const kin::ChainPose& arm0, const kin::ChainPose& arm1) const;

  const std::vector<ArmBody>& bodies() const;
  size_t pairCount() const;

  // Exact distance of two meshes placed in the world (0 when they touch or intersect).
  static double distance(const robot::Mesh& a, const Eigen::Isometry3d& pose_a, const robot::Mesh& b,
                         const Eigen::Isometry3d& pose_b);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sg::sim
