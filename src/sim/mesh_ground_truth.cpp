#include "sphereguard/sim/mesh_ground_truth.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <array>
#include <limits>
#include <set>
#include <string>

#include "sphereguard/common/error.h"
#include "sphereguard/sim/coarse_sphere_model.h"

namespace sg::sim {
namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Bvh> buildBvh(const robot::Mesh& mesh) {
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    triangles.emplace_back(static_cast<size_t>(t[0]), static_cast<size_t>(t[1]), static_cast<size_t>(t[2]));
  auto bvh = std::make_shared<Bvh>();
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  bvh->addSubModel(points, triangles);
  bvh->endModel();
  return bvh;
}

// Spheres that together contain a body: a lower bound of its distance to another body
// (min over sphere pairs of the gap), used to order and prune pairs. Slices along the
// principal axis keep the bound tight for long links.
constexpr int kBoundSpheres = 4;

struct PairDistance {
  double distance;
  Eigen::Vector3d point_a, point_b;
};

// `cutoff`: FCL prunes every bounding volume at least that far apart, so a pair farther than
// it costs a few bounding-volume tests; its result is then the cutoff itself.
struct Candidate {
  double lower_bound;
  size_t a, b;
};

PairDistance bvhDistance(const Bvh& a, const Eigen::Isometry3d& pose_a, const Bvh& b, const Eigen::Isometry3d& pose_b,
                         double cutoff = std::numeric_limits<double>::max()) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  fcl::DistanceResultd result(cutoff);
  fcl::distance(&a, fcl::Transform3d(pose_a.matrix()), &b, fcl::Transform3d(pose_b.matrix()), request, result);
  // FCL reports a negative value (not a penetration depth) for intersecting meshes.
  PairDistance out{std::max(0.0, result.min_distance), result.nearest_points[0], result.nearest_points[1]};
  return out;
}

}  // namespace

struct MeshGroundTruth::Impl {
  std::vector<ArmBody> bodies;
  std::vector<std::shared_ptr<Bvh>> bvhs;
  std::vector<std::vector<config::ControlSphere>> bounds;  // per body, link frame
  std::vector<std::pair<size_t, size_t>> pairs;            // the body pairs checked

  // `checked(a, b)`: whether bodies a and b (a < b, indices into the kept bodies) are a pair.
  template <class Checked>
  Impl(std::vector<ArmBody> given, Checked checked) {
    for (auto& body : given) {
      if (body.mesh.empty()) continue;
      bvhs.push_back(buildBvh(body.mesh));
      bounds.push_back(enclosingSliceSpheres(body.mesh, kBoundSpheres));
      bodies.push_back(std::move(body));
    }
    for (size_t a = 0; a < bodies.size(); ++a)
      for (size_t b = a + 1; b < bodies.size(); ++b)
        if (checked(bodies[a], bodies[b])) pairs.emplace_back(a, b);
  }

  Eigen::Isometry3d poseOf(size_t body, const kin::ChainPose& arm0, const kin::ChainPose& arm1) const {
    const ArmBody& b = bodies[body];
    if (b.arm == kStaticBody) return b.placement;
    return (b.arm == 0 ? arm0 : arm1).frames[static_cast<size_t>(b.frame)] * b.placement;
  }

  // Every checked pair with the lower bound of its distance from the enclosing spheres,
  // closest first.
  std::vector<Candidate> candidatePairs(const kin::ChainPose& arm0, const kin::ChainPose& arm1) const {
    // Tens of pairs for the robots we know; a small vector is fine here (the simulation is
    // not the real-time loop).
    std::vector<std::array<Eigen::Vector3d, kBoundSpheres>> centers(bodies.size());
    for (size_t body = 0; body < bodies.size(); ++body) {
      const Eigen::Isometry3d pose = poseOf(body, arm0, arm1);
      for (size_t i = 0; i < bounds[body].size(); ++i) centers[body][i] = pose * bounds[body][i].center;
    }
    std::vector<Candidate> candidates;
    candidates.reserve(pairs.size());
    for (const auto& [a, b] : pairs) {
      const auto& sa = bounds[a];
      const auto& sb = bounds[b];
      double bound = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < sa.size(); ++i)
        for (size_t j = 0; j < sb.size(); ++j)
          bound = std::min(bound, (centers[a][i] - centers[b][j]).norm() - sa[i].radius - sb[j].radius);
      candidates.push_back({bound, a, b});
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.lower_bound < y.lower_bound; });
    return candidates;
  }
};

namespace {

bool acrossArms(const ArmBody& a, const ArmBody& b) { return a.arm != b.arm && a.arm >= 0 && b.arm >= 0; }

// The bodies of a one-arm robot and the pairs its ground truth checks (see the header).
std::vector<ArmBody> oneArmBodies(const robot::RobotModel& robot, const config::ArmModel& arm,
                                  const config::ControlModel& model, robot::GeometryKind kind) {
  std::vector<ArmBody> bodies;
  const kin::Chain& chain = arm.chain;
  for (int k = 1; k <= chain.dof(); ++k)
    bodies.push_back({0, k, chain.joints()[static_cast<size_t>(k) - 1].link,
                      robot.rigidBodyMesh(chain.joints()[static_cast<size_t>(k) - 1].link, kind),
                      Eigen::Isometry3d::Identity()});
  for (const config::AttachedLink& attached : arm.attached_links)
    bodies.push_back({0, attached.frame, attached.link, robot.rigidBodyMesh(attached.link, kind), attached.offset});
  for (const config::BodyLink& body : model.body_links)
    bodies.push_back({kStaticBody, 0, body.link, robot.rigidBodyMesh(body.link, kind), body.pose});
  if (model.body_links.empty())
    bodies.push_back({kStaticBody, 0, chain.baseLink(), robot.rigidBodyMesh(chain.baseLink(), kind), chain.mount()});
  return bodies;
}

}  // namespace

MeshGroundTruth::MeshGroundTruth(const robot::RobotModel& robot, const config::ControlModel& model,
                                 robot::GeometryKind kind) {
  if (model.arms.size() != 2)
    throw Error(ErrorKind::Arm, model.robot_name, "arms", "the simulation takes two arms (or one and the placeholder), the model has " +
                                                        std::to_string(model.arms.size()));
  if (config::isPaddedOneArm(model)) {
    std::set<std::pair<std::string, std::string>> touching;  // ignored by construction, both orders
    for (const config::IgnoredPair& pair : model.ignored_pairs) {
      if (pair.reason == "never") continue;
      touching.insert({pair.link_a, pair.link_b});
      touching.insert({pair.link_b, pair.link_a});
    }
    auto checked = [&](const ArmBody& a, const ArmBody& b) {
      if (a.arm == kStaticBody && b.arm == kStaticBody) return false;
      if (a.arm == b.arm && std::abs(a.frame - b.frame) <= 1) return false;  // one rigid body or one joint apart
      return touching.count({a.link, b.link}) == 0;
    };
    impl_ = std::make_unique<Impl>(oneArmBodies(robot, model.arms[0], model, kind), checked);
    if (impl_->pairs.empty())
      throw Error(ErrorKind::Geometry, robot.urdfPath().string(), model.arms[0].name,
                  std::string("no pair of the arm's ") + robot::geometryKindName(kind) +
                      " bodies (with the body, or two joints apart) for the ground truth");
    return;
  }
  std::vector<ArmBody> bodies;
  for (int arm = 0; arm < 2; ++arm) {
    const kin::Chain& chain = model.arms[static_cast<size_t>(arm)].chain;
    for (int k = 1; k <= chain.dof(); ++k) {
      ArmBody body;
      body.arm = arm;
      body.frame = k;
      body.link = chain.joints()[static_cast<size_t>(k) - 1].link;
      body.mesh = robot.rigidBodyMesh(body.link, kind);
      if (!body.mesh.empty()) bodies.push_back(std::move(body));
    }
    for (const config::AttachedLink& attached : model.arms[static_cast<size_t>(arm)].attached_links)
      bodies.push_back({arm, attached.frame, attached.link, robot.rigidBodyMesh(attached.link, kind), attached.offset});
  }
  std::array<bool, 2> has_body{};
  for (const ArmBody& body : bodies) has_body[static_cast<size_t>(body.arm)] = true;
  if (!has_body[0] || !has_body[1])
    throw Error(ErrorKind::Geometry, robot.urdfPath().string(), model.arms[has_body[0] ? 1 : 0].name,
                std::string("the arm has no ") + robot::geometryKindName(kind) + " geometry for the ground truth");
  impl_ = std::make_unique<Impl>(std::move(bodies), acrossArms);
}

MeshGroundTruth::MeshGroundTruth(std::vector<ArmBody> bodies) : impl_(std::make_unique<Impl>(std::move(bodies), acrossArms)) {}
MeshGroundTruth::~MeshGroundTruth() = default;
MeshGroundTruth::MeshGroundTruth(MeshGroundTruth&&) noexcept = default;
MeshGroundTruth& MeshGroundTruth::operator=(MeshGroundTruth&&) noexcept = default;

const std::vector<ArmBody>& MeshGroundTruth::bodies() const { return impl_->bodies; }
size_t MeshGroundTruth::pairCount() const { return impl_->pairs.size(); }

double MeshGroundTruth::lowerBound(const kin::ChainPose& arm0, const kin::ChainPose& arm1) const {
  const std::vector<Candidate> candidates = impl_->candidatePairs(arm0, arm1);
  return candidates.empty() ? std::numeric_limits<double>::infinity() : std::max(0.0, candidates.front().lower_bound);
}

MeshDistance MeshGroundTruth::minimumDistance(const kin::ChainPose& arm0, const kin::ChainPose& arm1,
                                              double cutoff) const {
  const Impl& d = *impl_;
  auto poseOf = [&](size_t body) { return d.poseOf(body, arm0, arm1); };
  MeshDistance best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const Candidate& c : d.candidatePairs(arm0, arm1)) {
    // What a pair must beat: the best distance so far, or the cutoff before one is found.
    const double bar = std::min(best.distance, cutoff);
    if (c.lower_bound >= bar) break;
    const PairDistance pd = bvhDistance(*d.bvhs[c.a], poseOf(c.a), *d.bvhs[c.b], poseOf(c.b),
                                        std::isfinite(bar) ? bar : std::numeric_limits<double>::max());
    if (pd.distance < bar) {
      best.distance = pd.distance;
      best.arm_a = d.bodies[c.a].arm;
      best.frame_a = d.bodies[c.a].frame;
      best.arm_b = d.bodies[c.b].arm;
      best.frame_b = d.bodies[c.b].frame;
      best.point_a = pd.point_a;
      best.point_b = pd.point_b;
      if (best.distance <= 0) break;
    }
  }
  best.collision = best.distance <= 0;
  return best;
}

double MeshGroundTruth::distance(const robot::Mesh& a, const Eigen::Isometry3d& pose_a, const robot::Mesh& b,
                                 const Eigen::Isometry3d& pose_b) {
  if (a.empty() || b.empty()) throw Error(ErrorKind::Geometry, "mesh distance: empty mesh");
  return bvhDistance(*buildBvh(a), pose_a, *buildBvh(b), pose_b).distance;
}

}  // namespace sg::sim
