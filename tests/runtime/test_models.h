#pragma once
// A synthetic two-arm robot for the runtime tests and benchmarks, usable without any URDF:
// two 7-DOF arms mounted 0.6 m apart (y = ±0.3) pointing forward (+x), joints alternating
// roll (arm axis) and yaw (about world −z at q = 0, i.e. sideways toward the other arm),
// N control spheres per arm evenly spaced along the links, and one torso sphere behind.
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/kinematics/chain.h"
#include "sphereguard/runtime/controller.h"

namespace sg::test {

inline constexpr double kArmSphereRadius = 0.06;
inline constexpr double kArmSphereMargin = 0.025;

// Segment lengths from each joint to the next (the last one to the tool frame).
inline const std::vector<double>& syntheticLinkLengths() {
  static const std::vector<double> lengths = {0.10, 0.25, 0.25, 0.20, 0.20, 0.08, 0.08};
  return lengths;
}

// `bend_limit`: the yaw joints' range ±bend_limit [rad]; beyond about 2.4 an arm can fold
// onto itself (its intra-arm pairs come into reach).
inline config::ArmModel makeSyntheticArm(const std::string& name, double mount_y, int spheres, double bend_limit = 2.0) {
  std::vector<kin::ChainJoint> joints;
  const auto& lengths = syntheticLinkLengths();
  for (int k = 0; k < 7; ++k) {
    kin::ChainJoint joint;
    joint.name = name + "_joint" + std::to_string(k + 1);
    joint.type = kin::JointType::Revolute;
    joint.origin = Eigen::Isometry3d::Identity();
    joint.origin.translation() = Eigen::Vector3d(0, 0, k == 0 ? 0.05 : lengths[static_cast<size_t>(k - 1)]);
    const bool roll = k % 2 == 0;
    joint.axis = roll ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    joint.lower = roll ? -2.8 : -bend_limit;
    joint.upper = roll ? 2.8 : bend_limit;
    joint.max_velocity = 2.0;
    joint.link = name + "_link" + std::to_string(k + 1);
    joints.push_back(joint);
  }
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.translation() = Eigen::Vector3d(0, mount_y, 0);
  mount.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // arm z → world x
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();
  tip.translation() = Eigen::Vector3d(0, 0, lengths.back());

  config::ArmModel arm;
  arm.name = name;
  arm.chain = kin::Chain(name + "_base", mount, joints, name + "_link7", tip);
  double total = 0;
  for (double length : lengths) total += length;
  for (int s = 0; s < spheres; ++s) {
    double along = (s + 0.5) * total / spheres;
    int frame = 1;
    while (frame < 7 && along > lengths[static_cast<size_t>(frame - 1)]) {
      along -= lengths[static_cast<size_t>(frame - 1)];
      ++frame;
    }
    config::ControlSphere sphere;
    sphere.link = name + "_link" + std::to_string(frame);
    sphere.frame = frame;
    sphere.center = Eigen::Vector3d(0, 0, along);
    sphere.radius = kArmSphereRadius;
    sphere.margin = kArmSphereMargin;
    arm.spheres.push_back(sphere);
  }
  return arm;
}

// Gives every arm joint of `model` this acceleration limit [rad/s², m/s²].
inline void setAccelerationLimits(config::ControlModel& model, double limit) {
  for (auto& arm : model.arms) {
    std::vector<kin::ChainJoint> joints = arm.chain.joints();
    for (auto& joint : joints) joint.max_acceleration = limit;
    arm.chain = kin::Chain(arm.chain.baseLink(), arm.chain.mount(), std::move(joints), arm.chain.tipLink(),
                           arm.chain.tipOffset());
  }
}

inline config::ControlModel makeTwoArmModel(int spheres_per_arm = 10,
                                            config::ControllerMode mode = config::ControllerMode::Guarded,
                                            double bend_limit = 2.0) {
  config::ControlModel model;
  model.robot_name = "synthetic_two_arm";
  model.arms.push_back(makeSyntheticArm("left", 0.3, spheres_per_arm, bend_limit));
  model.arms.push_back(makeSyntheticArm("right", -0.3, spheres_per_arm, bend_limit));
  config::BodySphere torso;
  torso.link = "torso";
  torso.center = Eigen::Vector3d(-0.25, 0, 0);
  torso.radius = 0.15;
  torso.margin = 0.025;
  model.body.push_back(torso);
  model.body_links.push_back({"torso", Eigen::Isometry3d::Identity()});
  for (const std::string side : {"left", "right"}) {
    model.ignored_pairs.push_back({side + "_base", side + "_link1", "adjacent"});
    for (int k = 1; k < 7; ++k)
      model.ignored_pairs.push_back(
          {side + "_link" + std::to_string(k), side + "_link" + std::to_string(k + 1), "adjacent"});
    // Links two joints apart touch around the short link between them in most postures.
    for (int k = 1; k < 6; ++k)
      model.ignored_pairs.push_back(
          {side + "_link" + std::to_string(k), side + "_link" + std::to_string(k + 2), "always"});
  }
  model.controller.mode = mode;
  return model;
}

// Two one-joint "arms" sliding along world y (prismatic, axis +y), mounted at y = ±0.3,
// one sphere each at the slider origin: left r = 0.1, m = 0.05; right r = 0.15, m = 0.1.
// Small enough that every quantity of the method can be computed by hand:
// J_c = J_e,lin = (0, 1, 0), β = (0.6 + q_L − q_R − 0.25) / 0.15.
inline config::ControlModel makeSliderModel(config::ControllerMode mode = config::ControllerMode::Paper) {
  config::ControlModel model;
  model.robot_name = "sliders";
  for (const std::string side : {"left", "right"}) {
    kin::ChainJoint joint;
    joint.name = side + "_slide";
    joint.type = kin::JointType::Prismatic;
    joint.axis = Eigen::Vector3d::UnitY();
    joint.lower = -0.5;
    joint.upper = 0.5;
    joint.max_velocity = 1.0;
    joint.link = side + "_slider";
    Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
    mount.translation() = Eigen::Vector3d(0, side == "left" ? 0.3 : -0.3, 0);
    config::ArmModel arm;
    arm.name = side;
    arm.chain = kin::Chain(side + "_base", mount, {joint}, side + "_slider", Eigen::Isometry3d::Identity());
    config::ControlSphere sphere;
    sphere.link = side + "_slider";
    sphere.frame = 1;
    sphere.radius = side == "left" ? 0.1 : 0.15;
    sphere.margin = side == "left" ? 0.05 : 0.1;
    arm.spheres.push_back(sphere);
    model.arms.push_back(arm);
  }
  model.controller.mode = mode;
  return model;
}

// Two one-joint "arms" whose tools cross: the left one slides along world x on the line
// y = 0 (base at x = −0.4, so its tool is at (q − 0.4, 0, 0)), the right one along world y on
// x = 0 (tool at (0, q − 0.4, 0)); joint range [0, 0.8], 1 m/s. One sphere at each tool,
// r = 0.05, m = 0.025. Driven from q = 0 to q = 0.8 at the same speed they meet at the origin
// and, with speed scaling alone, stop there facing each other: neither can step aside.
inline config::ControlModel makeCrossingSlidersModel() {
  config::ControlModel model;
  model.robot_name = "crossing_sliders";
  for (const std::string side : {"left", "right"}) {
    kin::ChainJoint joint;
    joint.name = side + "_slide";
    joint.type = kin::JointType::Prismatic;
    joint.axis = side == "left" ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    joint.lower = 0.0;
    joint.upper = 0.8;
    joint.max_velocity = 1.0;
    joint.link = side + "_slider";
    Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
    mount.translation() = side == "left" ? Eigen::Vector3d(-0.4, 0, 0) : Eigen::Vector3d(0, -0.4, 0);
    config::ArmModel arm;
    arm.name = side;
    arm.chain = kin::Chain(side + "_base", mount, {joint}, side + "_slider", Eigen::Isometry3d::Identity());
    config::ControlSphere sphere;
    sphere.link = side + "_slider";
    sphere.frame = 1;
    sphere.radius = 0.05;
    sphere.margin = 0.025;
    arm.spheres.push_back(sphere);
    model.arms.push_back(arm);
  }
  model.controller.mode = config::ControllerMode::Guarded;
  model.controller.guard_clearance = 0.01;
  return model;
}

// A twist with linear part (x, y, z) and no rotation.
inline runtime::Twist linear(double x, double y, double z) {
  runtime::Twist t = runtime::Twist::Zero();
  t.head<3>() = Eigen::Vector3d(x, y, z);
  return t;
}

// Uniform random joint positions inside the limits of one arm.
inline runtime::JointVector randomConfiguration(const runtime::ModelArm& arm, std::mt19937_64& rng) {
  runtime::JointVector q(arm.chain.dof());
  for (int k = 0; k < q.size(); ++k) q[k] = std::uniform_real_distribution<double>(arm.lower[k], arm.upper[k])(rng);
  return q;
}

// World center of sphere `index` of `arm` at q (forward kinematics from scratch).
// J_e of `arm` at q, from the chain (not the controller's workspace).
inline Eigen::MatrixXd tipJacobianAt(const runtime::ModelArm& arm, const runtime::JointVector& q) {
  kin::ChainPose pose(arm.chain.dof());
  arm.chain.forward(q, pose);
  Eigen::MatrixXd jacobian(6, arm.chain.dof());
  arm.chain.tipJacobian(pose, jacobian);
  return jacobian;
}

inline Eigen::Vector3d sphereCenter(const runtime::ModelArm& arm, const runtime::JointVector& q, int index) {
  kin::ChainPose pose(arm.chain.dof());
  arm.chain.forward(q, pose);
  const runtime::ModelSphere& sphere = arm.spheres[static_cast<size_t>(index)];
  return pose.frames[static_cast<size_t>(sphere.frame)] * sphere.center;
}

// A configuration whose closest pair is a left/right pair inside the repulsion zone
// (β in (beta_lo, beta_hi)), on frames ≥ min_frame of both arms (where the repulsion moves
// the tool). Random search from `seed`; throws when none is found.
struct RepulsingPosture {
  std::array<runtime::JointVector, 2> q;
  runtime::SpherePair pair;
};
inline RepulsingPosture findRepulsingPosture(const runtime::ControllerModel& model, uint64_t seed, double beta_lo = 0.2,
                                             double beta_hi = 0.5, int min_frame = 4) {
  runtime::Controller controller(model);
  runtime::Input input = controller.makeInput();
  runtime::Output output = controller.makeOutput();
  std::mt19937_64 rng(seed);
  for (int attempt = 0; attempt < 500000; ++attempt) {
    for (int a = 0; a < 2; ++a) input.arms[static_cast<size_t>(a)].q = randomConfiguration(model.arm(a), rng);
    controller.reset();
    controller.update(input, output);
    const runtime::SpherePair pair = output.diagnostics.pair;
    if (pair.arm_b != runtime::kRight || !(output.diagnostics.beta_min > beta_lo && output.diagnostics.beta_min < beta_hi))
      continue;
    if (model.arm(runtime::kLeft).spheres[static_cast<size_t>(pair.sphere_a)].frame < min_frame ||
        model.arm(runtime::kRight).spheres[static_cast<size_t>(pair.sphere_b)].frame < min_frame)
      continue;
    return {{input.arms[0].q, input.arms[1].q}, pair};
  }
  throw std::runtime_error("no repulsing posture found");
}

// Gap d = ‖p_a − p_b‖ − r_a − r_b of a pair at the given configurations.
inline double pairGap(const runtime::ControllerModel& model, const runtime::SpherePair& pair,
                      const std::array<runtime::JointVector, 2>& q) {
  const runtime::ModelArm& arm_a = model.arm(pair.arm_a);
  const Eigen::Vector3d p_a = sphereCenter(arm_a, q[static_cast<size_t>(pair.arm_a)], pair.sphere_a);
  const double r_a = arm_a.spheres[static_cast<size_t>(pair.sphere_a)].radius;
  if (pair.arm_b == runtime::kBodyArm) {
    const auto& body = model.body()[static_cast<size_t>(pair.sphere_b)];
    return (p_a - body.center).norm() - r_a - body.radius;
  }
  const runtime::ModelArm& arm_b = model.arm(pair.arm_b);
  const Eigen::Vector3d p_b = sphereCenter(arm_b, q[static_cast<size_t>(pair.arm_b)], pair.sphere_b);
  return (p_a - p_b).norm() - r_a - arm_b.spheres[static_cast<size_t>(pair.sphere_b)].radius;
}

}  // namespace sg::test
