#include "runtime/controller_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "common/error.h"

namespace sg::runtime {
namespace {

using LinkPair = std::pair<std::string, std::string>;

LinkPair orderedPair(const std::string& a, const std::string& b) { return a < b ? LinkPair{a, b} : LinkPair{b, a}; }

// Upper bound of ‖p − o_b‖ for every joint b ≤ frame, over all configurations: the path
// from joint b's axis point to the sphere center runs through the later joints' origins,
// each a fixed translation (revolute) or a bounded slide (prismatic).
double sphereReach(const kin::Chain& chain, int frame, const Eigen::Vector3d& center) {
  double reach = center.norm();
  bool prismatic = false;
  for (int k = 0; k < frame; ++k) {
    const kin::ChainJoint& joint = chain.joints()[static_cast<size_t>(k)];
    if (k > 0) reach += joint.origin.translation().norm();
    if (joint.type == kin::JointType::Prismatic) {
      prismatic = true;
      reach += std::max(std::abs(joint.lower), std::abs(joint.upper));
    }
  }
  // A revolute-prismatic cross term of the Hessian has norm ≤ 1 (unit axes), not ≤ reach.
  return prismatic ? std::max(reach, 1.0) : reach;
}

}  // namespace

ControllerModel::ControllerModel(const config::ControlModel& model, RuntimeOptions options, const std::string& source)
    : parameters_(model.controller), options_(options) {
  auto fail = [&](const std::string& element, const std::string& what) {
    throw Error(ErrorKind::ControlYaml, source, element, what);
  };
  if (model.arms.size() != 2)
    fail("arms", "the runtime controller needs exactly two arms, got " + std::to_string(model.arms.size()));
  if (!(parameters_.rate_hz > 0.0) || !std::isfinite(parameters_.rate_hz)) fail("controller.rate_hz", "must be > 0");
  if (!(parameters_.v_max >= 0.0) || !std::isfinite(parameters_.v_max)) fail("controller.v_max", "must be >= 0");
  if (!(parameters_.damping > 0.0) || !std::isfinite(parameters_.damping))
    fail("controller.damping", "must be > 0 (the pseudo-inverse must stay defined at singularities)");
  if (!std::isfinite(parameters_.alpha)) fail("controller.alpha", "must be finite");
  if (!(parameters_.guard_clearance >= 0.0) || !std::isfinite(parameters_.guard_clearance))
    fail("controller.guard_clearance", "must be >= 0 [m]");
  if (!(options_.guard_gain > 0.0 && options_.guard_gain < 1.0)) fail("guard_gain", "must be in (0, 1)");

  // Left is the arm named "left" when there is one, otherwise the first arm.
  int left = 0;
  if (model.arms[1].name == "left" || (model.arms[0].name != "left" && model.arms[0].name == "right")) left = 1;
  const config::ArmModel* ordered[2] = {&model.arms[static_cast<size_t>(left)], &model.arms[static_cast<size_t>(1 - left)]};

  for (const config::ArmModel* source_arm : ordered) {
    const std::string element = "arms." + source_arm->name;
    ModelArm arm;
    arm.name = source_arm->name;
    arm.chain = source_arm->chain;
    const int dof = arm.chain.dof();
    if (dof < 1 || dof > kMaxDof)
      fail(element, "has " + std::to_string(dof) + " joints; the runtime supports 1.." + std::to_string(kMaxDof));
    arm.lower.resize(dof);
    arm.upper.resize(dof);
    arm.max_velocity.resize(dof);
    for (int k = 0; k < dof; ++k) {
      const kin::ChainJoint& joint = arm.chain.joints()[static_cast<size_t>(k)];
      arm.lower[k] = joint.type == kin::JointType::Continuous ? -std::numeric_limits<double>::infinity() : joint.lower;
      arm.upper[k] = joint.type == kin::JointType::Continuous ? std::numeric_limits<double>::infinity() : joint.upper;
      arm.max_velocity[k] = joint.max_velocity;
      if (!(joint.max_velocity > 0.0) || !std::isfinite(joint.max_velocity))
        fail(element + ".joints." + joint.name, "velocity limit must be > 0 and finite");
      if (!(arm.lower[k] <= arm.upper[k])) fail(element + ".joints." + joint.name, "lower limit above upper limit");
    }
    for (size_t s = 0; s < source_arm->spheres.size(); ++s) {
      const config::ControlSphere& sphere = source_arm->spheres[s];
      const std::string sphere_element = element + ".spheres[" + std::to_string(s) + "]";
      if (sphere.frame < 0 || sphere.frame > dof) fail(sphere_element + ".frame", "out of range 0.." + std::to_string(dof));
      if (!(sphere.radius >= 0.0) || !(sphere.margin >= 0.0) || !sphere.center.allFinite())
        fail(sphere_element, "radius and margin must be >= 0 and the center finite");
      arm.spheres.push_back({sphere.link, sphere.frame, sphere.center, sphere.radius, sphere.margin,
                             sphereReach(arm.chain, sphere.frame, sphere.center)});
    }
    arm.radii.resize(static_cast<Eigen::Index>(arm.spheres.size()));
    for (size_t s = 0; s < arm.spheres.size(); ++s) arm.radii[static_cast<Eigen::Index>(s)] = arm.spheres[s].radius;
    arms_.push_back(std::move(arm));
  }
  for (const config::BodySphere& sphere : model.body)
    body_.push_back({sphere.link, sphere.center, sphere.radius, sphere.margin});

  const Eigen::Vector3d mounts = arms_[0].chain.mount().translation() - arms_[1].chain.mount().translation();
  if (mounts.norm() > 1e-9) fallback_direction_ = mounts.normalized();

  std::set<LinkPair> ignored;
  for (const config::IgnoredPair& pair : model.ignored_pairs) ignored.insert(orderedPair(pair.link_a, pair.link_b));
  auto isIgnored = [&](const std::string& a, const std::string& b) { return ignored.count(orderedPair(a, b)) > 0; };
  auto marginSum = [&](double a, double b, const std::string& element) {
    if (!(a + b > 0.0)) fail(element, "two spheres with zero margins: their index β is undefined");
    return a + b;
  };

  const auto& left_spheres = arms_[0].spheres;
  const auto& right_spheres = arms_[1].spheres;
  const double inf = std::numeric_limits<double>::infinity();
  cross_weight_.setZero(static_cast<Eigen::Index>(left_spheres.size()), static_cast<Eigen::Index>(right_spheres.size()));
  cross_mask_.setConstant(cross_weight_.rows(), cross_weight_.cols(), inf);
  for (size_t i = 0; i < left_spheres.size(); ++i) {
    for (size_t j = 0; j < right_spheres.size(); ++j) {
      const ModelSphere& a = left_spheres[i];
      const ModelSphere& b = right_spheres[j];
      // Two base-link spheres never move: no command can change their gap.
      if ((a.frame == 0 && b.frame == 0) || isIgnored(a.link, b.link)) continue;
      const auto row = static_cast<Eigen::Index>(i), col = static_cast<Eigen::Index>(j);
      cross_weight_(row, col) = 1.0 / marginSum(a.margin, b.margin, "arms: spheres " + a.link + "/" + b.link);
      cross_mask_(row, col) = 0.0;
      cross_pairs_.push_back({kLeft, static_cast<int>(i), kRight, static_cast<int>(j)});
    }
  }
  if (parameters_.intra_arm_pairs) {
    for (int a = 0; a < kArmCount; ++a) {
      const auto& spheres = arms_[static_cast<size_t>(a)].spheres;
      for (size_t i = 0; i < spheres.size(); ++i) {
        for (size_t j = i + 1; j < spheres.size(); ++j) {
          // Spheres of one frame, or of two frames joined by one joint, keep (nearly) their
          // distance whatever the command: only links at least two joints apart can be
          // steered away from each other.
          if (std::abs(spheres[i].frame - spheres[j].frame) < 2 || spheres[i].link == spheres[j].link ||
              isIgnored(spheres[i].link, spheres[j].link))
            continue;
          marginSum(spheres[i].margin, spheres[j].margin, "arms: spheres " + spheres[i].link + "/" + spheres[j].link);
          intra_pairs_.push_back({a, static_cast<int>(i), a, static_cast<int>(j)});
        }
      }
    }
  }
  if (parameters_.bodyPairsOn()) {
    for (int a = 0; a < kArmCount; ++a) {
      const auto& spheres = arms_[static_cast<size_t>(a)].spheres;
      for (size_t i = 0; i < spheres.size(); ++i) {
        for (size_t b = 0; b < body_.size(); ++b) {
          if (spheres[i].frame == 0 || isIgnored(spheres[i].link, body_[b].link)) continue;
          marginSum(spheres[i].margin, body_[b].margin, "body: spheres " + spheres[i].link + "/" + body_[b].link);
          body_pairs_.push_back({a, static_cast<int>(i), kBodyArm, static_cast<int>(b)});
        }
      }
    }
  }
}

}  // namespace sg::runtime
