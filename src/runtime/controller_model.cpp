#include "sphereguard/runtime/controller_model.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <utility>

#include "sphereguard/common/error.h"
#include "sphereguard/runtime/segment_distance.h"

namespace sg::runtime {
namespace {

using LinkPair = std::pair<std::string, std::string>;

LinkPair orderedPair(const std::string& a, const std::string& b) { return a < b ? LinkPair{a, b} : LinkPair{b, a}; }

// Upper bound of ‖p − o_b‖ for every joint b ≤ frame, over all configurations: the path
// from joint b's axis point to the sphere center runs through the later joints' origins,
// each a fixed translation (revolute) or a bounded slide (prismatic).
double sphereReach(const kin::Chain& chain, int frame, const Eigen::Vector3d& center, double position_tolerance) {
  double reach = center.norm();
  bool prismatic = false;
  for (int k = 0; k < frame; ++k) {
    const kin::ChainJoint& joint = chain.joints()[static_cast<size_t>(k)];
    if (k > 0) reach += joint.origin.translation().norm();
    if (joint.type == kin::JointType::Prismatic) {
      prismatic = true;
      reach += std::max(std::abs(joint.lower), std::abs(joint.upper)) + position_tolerance;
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
  // A placeholder arm (config::isPlaceholderArm, the simulation's second arm of a one-arm
  // robot) is no arm.
  std::vector<const config::ArmModel*> given;
  for (const config::ArmModel& arm : model.arms)
    if (!config::isPlaceholderArm(arm)) given.push_back(&arm);
  if (given.empty() || given.size() > 2)
    fail("arms", "the runtime controller needs one or two arms, got " + std::to_string(given.size()));
  arm_count_ = static_cast<int>(given.size());
  if (!(parameters_.rate_hz > 0.0) || !std::isfinite(parameters_.rate_hz)) fail("controller.rate_hz", "must be > 0");
  if (!(parameters_.v_max >= 0.0) || !std::isfinite(parameters_.v_max)) fail("controller.v_max", "must be >= 0");
  if (!(parameters_.damping > 0.0) || !std::isfinite(parameters_.damping))
    fail("controller.damping", "must be > 0 (the pseudo-inverse must stay defined at singularities)");
  if (!std::isfinite(parameters_.alpha)) fail("controller.alpha", "must be finite");
  if (!(parameters_.guard_clearance >= 0.0) || !std::isfinite(parameters_.guard_clearance))
    fail("controller.guard_clearance", "must be >= 0 [m]");
  if (!(parameters_.yield_after > 0.0) || !std::isfinite(parameters_.yield_after))
    fail("controller.yield_after", "must be > 0 [s]");
  if (!(parameters_.yield_speed > 0.0) || !std::isfinite(parameters_.yield_speed))
    fail("controller.yield_speed", "must be > 0 [m/s]");
  if (!(options_.guard_gain > 0.0 && options_.guard_gain < 1.0)) fail("guard_gain", "must be in (0, 1)");
  if (options_.late_ticks < 0) fail("late_ticks", "must be >= 0");
  if (!(options_.blend_speed > 0.0)) fail("blend_speed", "must be > 0");
  if (!(options_.projection_scale_limit >= 1.0)) fail("projection_scale_limit", "must be >= 1");
  if (!(options_.pair_blend >= 0.0)) fail("pair_blend", "must be >= 0");
  if (options_.yield_episodes < 0) fail("yield_episodes", "must be >= 0 (0: no limit)");
  if (options_.history_capacity < 2) fail("history_capacity", "must be >= 2");

  // Left is the arm named "left" when there is one, otherwise the first arm. A one-arm
  // robot's arm is kLeft, and kRight is an empty arm (no joints, no spheres).
  int left = 0;
  if (arm_count_ == 2 && (given[1]->name == "left" || (given[0]->name != "left" && given[0]->name == "right")))
    left = 1;
  std::vector<const config::ArmModel*> ordered = {given[static_cast<size_t>(left)]};
  if (arm_count_ == 2) ordered.push_back(given[static_cast<size_t>(1 - left)]);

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
    arm.max_acceleration.resize(dof);
    for (int k = 0; k < dof; ++k) {
      const kin::ChainJoint& joint = arm.chain.joints()[static_cast<size_t>(k)];
      arm.lower[k] = joint.type == kin::JointType::Continuous ? -std::numeric_limits<double>::infinity() : joint.lower;
      arm.upper[k] = joint.type == kin::JointType::Continuous ? std::numeric_limits<double>::infinity() : joint.upper;
      arm.max_velocity[k] = joint.max_velocity;
      arm.prismatic[static_cast<size_t>(k)] = joint.type == kin::JointType::Prismatic;
      if (!(joint.max_velocity > 0.0) || !std::isfinite(joint.max_velocity))
        fail(element + ".joints." + joint.name, "velocity limit must be > 0 and finite");
      if (!(joint.max_acceleration >= 0.0))
        fail(element + ".joints." + joint.name, "acceleration limit must be >= 0 (0: none)");
      arm.max_acceleration[k] =
          joint.max_acceleration > 0.0 ? joint.max_acceleration : std::numeric_limits<double>::infinity();
      if (!(arm.lower[k] <= arm.upper[k])) fail(element + ".joints." + joint.name, "lower limit above upper limit");
      if (std::isfinite(arm.max_acceleration[k]))
        arm.longest_stop_time = std::max(arm.longest_stop_time, arm.max_velocity[k] / arm.max_acceleration[k]);
    }
    for (size_t s = 0; s < source_arm->spheres.size(); ++s) {
      const config::ControlSphere& sphere = source_arm->spheres[s];
      const std::string sphere_element = element + ".spheres[" + std::to_string(s) + "]";
      if (sphere.frame < 0 || sphere.frame > dof) fail(sphere_element + ".frame", "out of range 0.." + std::to_string(dof));
      if (!(sphere.radius >= 0.0) || !(sphere.margin >= 0.0) || !sphere.center.allFinite())
        fail(sphere_element, "radius and margin must be >= 0 and the center finite");
      ModelSphere model_sphere{sphere};
      model_sphere.reach = sphereReach(arm.chain, sphere.frame, sphere.center, options_.position_tolerance);
      arm.spheres.push_back(model_sphere);
    }
    arms_.push_back(std::move(arm));
  }
  if (arm_count_ == 1) arms_.emplace_back();  // the empty right arm: dof 0, its mount the root
  for (const config::BodySphere& sphere : model.body) body_.push_back(ModelBodySphere{sphere});

  // One arm: coinciding centers (an arm sphere on a body sphere) are pushed up, away from
  // a base below.
  const Eigen::Vector3d mounts = arms_[0].chain.mount().translation() - arms_[1].chain.mount().translation();
  if (arm_count_ == 1)
    fallback_direction_ = Eigen::Vector3d::UnitZ();
  else if (mounts.norm() > 1e-9)
    fallback_direction_ = mounts.normalized();
  yield_arm_ = -1;
  for (int a = 0; a < arm_count_; ++a)
    if (arms_[static_cast<size_t>(a)].name == parameters_.yield_arm) yield_arm_ = a;
  if (yield_arm_ < 0) {
    // The default names the right arm; a robot whose arms have other names yields with its
    // second arm (a one-arm robot never yields: there is no other arm to let pass).
    if (parameters_.yield_arm != config::ControllerParameters{}.yield_arm)
      fail("controller.yield_arm", "'" + parameters_.yield_arm + "' is not one of the arms (" + arms_[0].name +
                                       (arm_count_ == 2 ? ", " + arms_[1].name : std::string()) + ")");
    yield_arm_ = arm_count_ == 2 ? kRight : kLeft;
  }
  buildPairs(model, source);
}

int ControllerModel::pairCount(PairKind kind) const {
  int count = 0;
  for (const PairBlock& block : blocks_)
    if (block.kind == kind) count += block.end - block.begin;
  return count;
}

void ControllerModel::buildGroups() {
  // Groups: the spheres of one frame of one arm, and the body spheres of one link.
  auto finishGroup = [](SphereGroup& group, const std::vector<std::pair<Eigen::Vector3d, double>>& members) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& member : members) sum += member.first;
    group.center = sum / static_cast<double>(members.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const auto& member : members) {
      group.spread = std::max(group.spread, (member.first - group.center).norm());
      group.radius = std::max(group.radius, (member.first - group.center).norm() + member.second);
      scatter += (member.first - group.center) * (member.first - group.center).transpose();
    }
    // The capsule's axis: the centers' principal direction, from the first to the last
    // center along it (the group's center lies on it, so the capsule is never wider than
    // the bounding sphere about that center).
    const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
    double first = 0.0, last = 0.0;
    for (const auto& member : members) {
      const double along = axis.dot(member.first - group.center);
      first = std::min(first, along);
      last = std::max(last, along);
    }
    group.axis_start = group.center + first * axis;
    group.axis_end = group.center + last * axis;
    for (const auto& member : members)
      group.capsule_radius =
          std::max(group.capsule_radius,
                   std::sqrt(pointSegmentDistance2(member.first, group.axis_start, group.axis_end)) + member.second);
  };
  for (int a = 0; a < kArmCount; ++a) {
    auto& spheres = arms_[static_cast<size_t>(a)].spheres;
    for (int frame = 0; frame <= dof(a); ++frame) {
      std::vector<std::pair<Eigen::Vector3d, double>> members;
      SphereGroup group;
      group.arm = a;
      group.frame = frame;
      group.first_member = static_cast<int>(group_members_.size());
      for (size_t i = 0; i < spheres.size(); ++i) {
        ModelSphere& sphere = spheres[i];
        if (sphere.frame != frame) continue;
        members.emplace_back(sphere.center, sphere.radius);
        group.reach = std::max(group.reach, sphere.reach);
        sphere.group = static_cast<int>(groups_.size());
        group_members_.push_back(static_cast<int>(i));
      }
      group.member_count = static_cast<int>(members.size());
      if (members.empty()) continue;
      finishGroup(group, members);
      groups_.push_back(group);
    }
  }
  std::vector<std::string> body_links;
  for (const auto& sphere : body_)
    if (std::find(body_links.begin(), body_links.end(), sphere.link) == body_links.end()) body_links.push_back(sphere.link);
  for (const std::string& link : body_links) {
    std::vector<std::pair<Eigen::Vector3d, double>> members;
    SphereGroup group;
    group.first_member = static_cast<int>(group_members_.size());
    for (size_t i = 0; i < body_.size(); ++i) {
      ModelBodySphere& sphere = body_[i];
      if (sphere.link != link) continue;
      members.emplace_back(sphere.center, sphere.radius);
      sphere.group = static_cast<int>(groups_.size());
      group_members_.push_back(static_cast<int>(i));
    }
    group.member_count = static_cast<int>(members.size());
    finishGroup(group, members);
    groups_.push_back(group);
  }
}

void ControllerModel::buildPairs(const config::ControlModel& model, const std::string& source) {
  buildGroups();
  std::set<LinkPair> ignored;
  for (const config::IgnoredPair& pair : model.ignored_pairs) ignored.insert(orderedPair(pair.link_a, pair.link_b));
  auto isIgnored = [&](const std::string& a, const std::string& b) { return ignored.count(orderedPair(a, b)) > 0; };
  auto weightOf = [&](double a, double b, const std::string& element) {
    if (!(a + b > 0.0))
      throw Error(ErrorKind::ControlYaml, source, element, "two spheres with zero margins: their index β is undefined");
    return 1.0 / (a + b);
  };
  struct End {
    const std::string* link;
    double radius, margin;
    int group, frame;
  };
  auto armEnd = [&](int a, int s) {
    const ModelSphere& sphere = arms_[static_cast<size_t>(a)].spheres[static_cast<size_t>(s)];
    return End{&sphere.link, sphere.radius, sphere.margin, sphere.group, sphere.frame};
  };
  // Appends the block of pairs between groups ga and gb that `accept` lets through.
  auto addBlock = [&](int ga, int gb, PairKind kind, int arm_a, int count_a, int arm_b, int count_b, auto accept) {
    PairBlock block;
    block.group_a = ga;
    block.group_b = gb;
    block.kind = kind;
    block.begin = static_cast<int>(pairs_.size());
    block.min_weight = std::numeric_limits<double>::infinity();
    for (int i = 0; i < count_a; ++i) {
      const End a = armEnd(arm_a, i);
      if (a.group != ga) continue;
      for (int j = 0; j < count_b; ++j) {
        const End b = arm_b == kBodyArm
                          ? End{&body_[static_cast<size_t>(j)].link, body_[static_cast<size_t>(j)].radius,
                                body_[static_cast<size_t>(j)].margin, body_[static_cast<size_t>(j)].group, 0}
                          : armEnd(arm_b, j);
        if (b.group != gb || !accept(i, j, a, b) || isIgnored(*a.link, *b.link)) continue;
        EvaluatedPair pair;
        pair.pair = {arm_a, i, arm_b, j};
        pair.radius_sum = a.radius + b.radius;
        pair.weight = weightOf(a.margin, b.margin, "spheres " + *a.link + "/" + *b.link);
        pair.margin_sum = a.margin + b.margin;
        block.min_weight = std::min(block.min_weight, pair.weight);
        pairs_.push_back(pair);
      }
    }
    block.end = static_cast<int>(pairs_.size());
    block.inverse_min_weight = 1.0 / block.min_weight;
    block.radius_sum = groups_[static_cast<size_t>(ga)].radius + groups_[static_cast<size_t>(gb)].radius;
    if (block.end > block.begin) blocks_.push_back(block);
  };
  const int left_count = static_cast<int>(arms_[kLeft].spheres.size());
  const int right_count = static_cast<int>(arms_[kRight].spheres.size());
  const int body_count = static_cast<int>(body_.size());
  const int group_count = static_cast<int>(groups_.size());
  for (int ga = 0; ga < group_count; ++ga)
    for (int gb = 0; gb < group_count; ++gb) {
      const SphereGroup& a = groups_[static_cast<size_t>(ga)];
      const SphereGroup& b = groups_[static_cast<size_t>(gb)];
      if (a.arm == kLeft && b.arm == kRight) {
        // Two base-link spheres never move: no command can change their gap.
        if (a.frame == 0 && b.frame == 0) continue;
        addBlock(ga, gb, PairKind::Cross, kLeft, left_count, kRight, right_count,
                 [](int, int, const End&, const End&) { return true; });
      } else if (parameters_.intra_arm_pairs && a.arm == b.arm && a.arm != kBodyArm && b.frame >= a.frame + 2) {
        // Spheres of one frame, or of two frames joined by one joint, keep (nearly) their
        // distance whatever the command: only links at least two joints apart can be
        // steered away from each other.
        const int count = a.arm == kLeft ? left_count : right_count;
        addBlock(ga, gb, PairKind::IntraArm, a.arm, count, a.arm, count,
                 [](int, int, const End& x, const End& y) { return *x.link != *y.link; });
      } else if (parameters_.bodyPairsOn(arm_count_) && a.arm != kBodyArm && b.arm == kBodyArm && a.frame > 0) {
        addBlock(ga, gb, PairKind::Body, a.arm, a.arm == kLeft ? left_count : right_count, kBodyArm, body_count,
                 [](int, int, const End&, const End&) { return true; });
      }
    }
}

}  // namespace sg::runtime
