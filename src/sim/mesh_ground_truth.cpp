#include "sim/mesh_ground_truth.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <array>
#include <limits>

#include "common/error.h"
#include "sim/coarse_sphere_model.h"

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
  std::vector<size_t> arm0_bodies, arm1_bodies;  // body indices per arm

  explicit Impl(std::vector<ArmBody> b) : bodies(std::move(b)) {
    for (size_t i = 0; i < bodies.size(); ++i) {
      if (bodies[i].mesh.empty()) continue;
      bvhs.push_back(buildBvh(bodies[i].mesh));
      bounds.push_back(enclosingSliceSpheres(bodies[i].mesh, kBoundSpheres));
      (bodies[i].arm == 0 ? arm0_bodies : arm1_bodies).push_back(bvhs.size() - 1);
    }
    // Keep bodies aligned with bvhs (drop empty ones).
    std::vector<ArmBody> kept;
    for (auto& body : bodies)
      if (!body.mesh.empty()) kept.push_back(std::move(body));
    bodies = std::move(kept);
  }

  // Every arm-0 × arm-1 body pair with the lower bound of its distance from the enclosing
  // spheres, closest first.
  std::vector<Candidate> candidatePairs(const kin::ChainPose& arm0, const kin::ChainPose& arm1) const {
      auto poseOf = [&](size_t body) -> const Eigen::Isometry3d& {
      const ArmBody& b = bodies[body];
      return (b.arm == 0 ? arm0 : arm1).frames[static_cast<size_t>(b.frame)];
    };
    // At most 7×7 = 49 pairs for the robots we know; a small vector is fine here (the
    // simulation is not the real-time loop).
    std::vector<Candidate> candidates;
    candidates.reserve(arm0_bodies.size() * arm1_bodies.size());
    std::array<Eigen::Vector3d, kBoundSpheres> ca, cb;
    for (size_t a : arm0_bodies) {
      const auto& sa = bounds[a];
      for (size_t i = 0; i < sa.size(); ++i) ca[i] = poseOf(a) * sa[i].center;
      for (size_t b : arm1_bodies) {
        const auto& sb = bounds[b];
        for (size_t j = 0; j < sb.size(); ++j) cb[j] = poseOf(b) * sb[j].center;
        double bound = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < sa.size(); ++i)
          for (size_t j = 0; j < sb.size(); ++j)
            bound = std::min(bound, (ca[i] - cb[j]).norm() - sa[i].radius - sb[j].radius);
        candidates.push_back({bound, a, b});
      }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.lower_bound < y.lower_bound; });
    return candidates;
  }
};

MeshGroundTruth::MeshGroundTruth(const robot::RobotModel& robot, const config::ControlModel& model,
                                 robot::GeometryKind kind) {
  if (model.arms.size() < 2)
    throw Error(ErrorKind::Arm, model.urdf, "arms", "the simulation needs two arms, the model has " +
                                                        std::to_string(model.arms.size()));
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
  }
  impl_ = std::make_unique<Impl>(std::move(bodies));
  if (impl_->arm0_bodies.empty() || impl_->arm1_bodies.empty())
    throw Error(ErrorKind::Geometry, robot.urdfPath().string(), model.arms[impl_->arm0_bodies.empty() ? 0 : 1].name,
                std::string("the arm has no ") + robot::geometryKindName(kind) + " geometry for the ground truth");
}

MeshGroundTruth::MeshGroundTruth(std::vector<ArmBody> bodies) : impl_(std::make_unique<Impl>(std::move(bodies))) {}
MeshGroundTruth::~MeshGroundTruth() = default;
MeshGroundTruth::MeshGroundTruth(MeshGroundTruth&&) noexcept = default;
MeshGroundTruth& MeshGroundTruth::operator=(MeshGroundTruth&&) noexcept = default;

const std::vector<ArmBody>& MeshGroundTruth::bodies() const { return impl_->bodies; }
size_t MeshGroundTruth::pairCount() const { return impl_->arm0_bodies.size() * impl_->arm1_bodies.size(); }

double MeshGroundTruth::lowerBound(const kin::ChainPose& arm0, const kin::ChainPose& arm1) const {
  const std::vector<Candidate> candidates = impl_->candidatePairs(arm0, arm1);
  return candidates.empty() ? std::numeric_limits<double>::infinity() : std::max(0.0, candidates.front().lower_bound);
}

MeshDistance MeshGroundTruth::minimumDistance(const kin::ChainPose& arm0, const kin::ChainPose& arm1,
                                              double cutoff) const {
  const Impl& d = *impl_;
  auto poseOf = [&](size_t body) -> const Eigen::Isometry3d& {
    const ArmBody& b = d.bodies[body];
    return (b.arm == 0 ? arm0 : arm1).frames[static_cast<size_t>(b.frame)];
  };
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
