#pragma once
/// @file
/// A serial kinematic chain (one arm): forward kinematics of every link, the 6×n
/// end-effector Jacobian and the 3×i linear Jacobian of a point fixed on link i.
/// Everything is expressed in the robot's root frame: `mount` is the fixed transform from
/// the root to the chain's base link. The per-tick calls allocate nothing once a ChainPose
/// has been sized with the chain's dof.
#include <Eigen/Geometry>
#include <string>
#include <vector>

/// Serial kinematic chains: forward kinematics and Jacobians.
namespace sg::kin {

/// A moving joint's kind (fixed joints are folded into the next joint's origin).
enum class JointType {
  Revolute,    ///< rotation within [lower, upper]
  Continuous,  ///< rotation without limits
  Prismatic,   ///< translation within [lower, upper]
};

/// "revolute", "continuous", "prismatic": the URDF's and the control-point YAML's names.
const char* jointTypeName(JointType type);

/// The documented default acceleration limit of a joint whose robot config gives none: the
/// joint reaches its velocity limit from rest in kDefaultAccelerationTime.
inline constexpr double kDefaultAccelerationTime = 0.25;  ///< [s]
/// max_velocity / kDefaultAccelerationTime.
inline double defaultAcceleration(double max_velocity) { return max_velocity / kDefaultAccelerationTime; }

/// One moving joint of a chain and the link it moves.
struct ChainJoint {
  std::string name;                                  ///< the URDF joint's name
  JointType type = JointType::Revolute;              ///< revolute, continuous or prismatic
  /// Transform from the previous moving link's frame (or the base link) to this joint's
  /// frame at q = 0. Fixed joints between two moving joints are folded into it.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit axis in the joint frame
  double lower = 0.0;                                ///< position limit (−inf when continuous)
  double upper = 0.0;                                ///< position limit (+inf when continuous)
  double max_velocity = 0.0;                         ///< rad/s or m/s
  /// rad/s² or m/s²; 0 = none given (the runtime then does not limit the acceleration). URDF
  /// `<limit>` has none: robot configs give them, else defaultAcceleration(max_velocity).
  double max_acceleration = 0.0;
  std::string link;                                  ///< the link this joint moves (its child)
};

/// The joint's acceleration limit: its own, else the documented default.
inline double accelerationLimit(const ChainJoint& joint) {
  return joint.max_acceleration > 0 ? joint.max_acceleration : defaultAcceleration(joint.max_velocity);
}

/// Pose of every frame of a chain at one configuration, in the root frame.
struct ChainPose {
  ChainPose() = default;
  explicit ChainPose(int dof) { resize(dof); }  ///< sized for a chain of `dof` joints
  void resize(int dof);                         ///< sizes every member for `dof` joints

  std::vector<Eigen::Isometry3d> frames;  ///< dof + 1: [0] base link, [k] link moved by joint k
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();  ///< tool frame
  Eigen::Matrix3Xd axes;                  ///< joint axes (unit), one column per joint
  Eigen::Matrix3Xd origins;               ///< points on each joint axis
  /// axes × origins, column by column: the moment of each joint axis about the root origin
  /// (a revolute joint turning at ω moves the root-frame origin, carried along, at −ω·moment).
  Eigen::Matrix3Xd moments;
};

/// A serial chain from a base link through its moving joints to a tool frame.
class Chain {
 public:
  Chain() = default;
  /// `mount`: root → base link; `joints` in order from the base; `tip_offset`: last moving
  /// link → tool frame (named `tip_link`). Axes are normalized.
  Chain(std::string base_link, Eigen::Isometry3d mount, std::vector<ChainJoint> joints, std::string tip_link,
        Eigen::Isometry3d tip_offset);

  int dof() const { return static_cast<int>(joints_.size()); }  ///< moving joints
  const std::vector<ChainJoint>& joints() const { return joints_; }  ///< from the base
  const std::string& baseLink() const { return base_link_; }  ///< the link the chain starts on
  const std::string& tipLink() const { return tip_link_; }  ///< the link the chain ends on
  const Eigen::Isometry3d& mount() const { return mount_; }  ///< root frame → base link
  /// Fixed transform from the last moving link's frame to the tool frame.
  const Eigen::Isometry3d& tipOffset() const { return tip_offset_; }

  /// Frame index of a link: 0 for the base link, k for the link moved by joint k, -1 if the
  /// link is not one of the chain's frames.
  int frameOfLink(const std::string& link) const;

  /// Fills `pose` (must be sized with dof()). Allocation-free.
  void forward(const Eigen::Ref<const Eigen::VectorXd>& q, ChainPose& pose) const;

  /// 6 × dof Jacobian of the tool frame origin: rows 0-2 linear, 3-5 angular, root frame.
  void tipJacobian(const ChainPose& pose, Eigen::Ref<Eigen::MatrixXd> jacobian) const;

  /// 3 × frame linear Jacobian of a point rigidly attached to frame `frame` (given in root
  /// coordinates) with respect to joints 1..frame. `jacobian` must have `frame` columns.
  void pointJacobian(const ChainPose& pose, int frame, const Eigen::Vector3d& point,
                     Eigen::Ref<Eigen::MatrixXd> jacobian) const;

 private:
  std::string base_link_;
  Eigen::Isometry3d mount_ = Eigen::Isometry3d::Identity();
  std::vector<ChainJoint> joints_;
  std::string tip_link_;
  Eigen::Isometry3d tip_offset_ = Eigen::Isometry3d::Identity();
  /// Per joint, what lets forward() skip work: an origin without rotation, an axis along a
  /// coordinate axis (then the joint's rotation only mixes two columns).
  struct JointShape {
    bool origin_unrotated = false;
    int coordinate_axis = -1;  ///< 0..2, or -1 for a general axis
    double axis_sign = 1.0;
  };
  std::vector<JointShape> shapes_;
};

}  // namespace sg::kin
