#pragma once
// A hand-built control model for the config tests (no URDF, no fit): two arms with
// awkward numbers everywhere a double is printed.
#include <cmath>
#include <random>

#include "sphereguard/config/control_document.h"
#include "sphereguard/config/rpy.h"

namespace sg::test {

inline Eigen::Isometry3d poseOf(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = xyz;
  pose.linear() = config::rotationFromRpy(rpy);
  return pose;
}

// `seed` varies every number; seed 0 uses hand-picked awkward values.
inline config::ControlDocument syntheticModel(unsigned seed = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-3.5, 3.5);
  auto value = [&](double fixed) { return seed == 0 ? fixed : u(rng); };
  auto positive = [&](double fixed) { return seed == 0 ? fixed : std::abs(u(rng)) + 1e-3; };

  config::ControlDocument model;
  model.robot_name = "synthetic robot";  // a space: must be quoted
  model.urdf = "/tmp/some where/robot.urdf";
  model.source_hash = "sha256:" + std::string(64, 'a');
  model.source_files = {"robot.urdf", "meshes/link 1.stl", "../shared/true"};
  model.geometry = "collision";

  for (int a = 0; a < 2; ++a) {
    config::ArmModel arm;
    arm.name = a == 0 ? "left" : "right";
    std::vector<kin::ChainJoint> joints;
    for (int k = 0; k < 7; ++k) {
      kin::ChainJoint joint;
      joint.name = arm.name + "_j" + std::to_string(k + 1);
      joint.link = arm.name + "_link" + std::to_string(k + 1);
      joint.type = k == 6 ? kin::JointType::Continuous : (k == 5 && a == 1 ? kin::JointType::Prismatic : kin::JointType::Revolute);
      // Near gimbal lock, exact quarter turns, thirds, tiny and huge values.
      const Eigen::Vector3d rpy = k == 1 ? Eigen::Vector3d(0.3, M_PI / 2, -0.7)
                                  : k == 2 ? Eigen::Vector3d(M_PI, -M_PI / 2 + 1e-13, 1.0 / 3.0)
                                           : Eigen::Vector3d(value(0.1 + 0.2), value(-1.0 / 3.0), value(2.0 / 7.0 * k));
      joint.origin = poseOf(Eigen::Vector3d(value(1e-300), value(5e-324), value(1e20 + k)), rpy);
      joint.axis = k == 3 ? Eigen::Vector3d(1, 2, 3) : Eigen::Vector3d(value(0.0), value(-0.0), 1.0);
      if (joint.type == kin::JointType::Continuous) {
        joint.lower = -std::numeric_limits<double>::infinity();
        joint.upper = std::numeric_limits<double>::infinity();
      } else {
        joint.lower = -positive(2.8973);
        joint.upper = positive(2.8973);
      }
      joint.max_velocity = positive(2.1750 + 1e-15 * k);
      joints.push_back(joint);
    }
    arm.chain = kin::Chain(arm.name + "_base", poseOf({0, a == 0 ? 0.3 : -0.3, value(0.9)}, {0, 0, value(M_PI / 4)}),
                           joints, arm.name + "_link7", poseOf({0, 0, 0.1034 + value(0.0)}, {0, 0, -M_PI / 4}));
    arm.tool_frame = a == 0 ? arm.name + "_tool" : "";
    config::AttachedLink hand;
    hand.link = arm.name + "_hand";
    hand.frame = 7;
    hand.offset = poseOf({0, 0, 0.107}, {0, 0, -M_PI / 4});
    arm.attached_links.push_back(hand);
    for (int i = 0; i < 9; ++i) {
      config::ControlSphere s;
      s.frame = i == 8 ? 7 : i;
      s.link = i == 8 ? hand.link : (i == 0 ? arm.chain.baseLink() : arm.chain.joints()[static_cast<size_t>(i - 1)].link);
      s.center = Eigen::Vector3d(value(0.1 * i), value(-1e-17), value(std::sqrt(2.0) / 10));
      s.radius = positive(0.05 + 1e-16 * i);
      s.margin = i == 3 ? 0.0 : positive(0.025);
      arm.spheres.push_back(s);
    }
    model.arms.push_back(arm);
  }
  model.body_links.push_back({"torso", poseOf({0, 0, 0.5}, {0, 0, value(0.0)})});
  model.body.push_back({{Eigen::Vector3d(0, value(1.0 / 3.0), 0.5), positive(0.2)}, "torso", positive(0.025)});
  model.ignored_pairs.push_back({"left_link1", "right_link1", "never"});
  model.ignored_pairs.push_back({"left_base", "torso", "adjacent"});
  model.ignored_pairs.push_back({"left_hand", "left_link7", "default"});
  model.controller.rate_hz = positive(50.0);
  model.controller.v_max = positive(0.25);
  model.controller.mode = config::ControllerMode::Paper;
  model.controller.intra_arm_pairs = true;
  // Every field off its default, so that round trips cover them.
  model.controller.nullspace = true;
  model.controller.body_pairs = seed % 3 == 0 ? std::optional<bool>() : std::optional<bool>(seed % 3 == 1);
  model.controller.yielding = false;
  model.controller.yield_rule = seed % 2 == 0 ? config::YieldRule::Priority : config::YieldRule::NearerTarget;
  model.controller.yield_arm = "left";
  model.controller.yield_after = positive(1.0 / 3.0);
  model.controller.yield_speed = positive(0.07);
  config::LinkMetrics m;
  m.link = "left_link1";
  m.n = 1;
  m.surface_coverage = 0.999;
  m.gap_p95 = 1.0 / 3.0 * 1e-4;
  m.volume_ratio = 1.8;
  m.fit_seconds = 0.1 + 0.2;
  model.metrics.push_back(m);
  return model;
}

}  // namespace sg::test
