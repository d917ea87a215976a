#include "sphereguard/sim/conservativeness_audit.h"

#include <algorithm>
#include <array>
#include <limits>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "sphereguard/common/parallel_for.h"
#include "sphereguard/sim/joint_sampling.h"
#include "sphereguard/sim/sphere_gap.h"
#include <Eigen/Cholesky>

namespace sg::sim {
namespace {

struct Sample {
  double gap = 0, distance = 0;
};

}  // namespace

AuditResult auditConservativeness(const config::ControlModel& model, const MeshGroundTruth& truth,
                                  const AuditOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const int n = std::max(0, options.configurations);
  std::vector<Sample> samples(static_cast<size_t>(n));
  const SphereGapEvaluator spheres(model);
  // Each configuration draws from its own seed: the samples do not depend on the threads.
  parallelFor(static_cast<size_t>(n), std::max(1, options.threads), [&](size_t index) {
    const int i = static_cast<int>(index);
    std::array<kin::ChainPose, 2> pose;
    std::array<Eigen::VectorXd, 2> q;
    Eigen::MatrixXd jacobian;
    for (int a = 0; a < 2; ++a) {
      pose[a].resize(model.arms[static_cast<size_t>(a)].chain.dof());
      q[a].resize(model.arms[static_cast<size_t>(a)].chain.dof());
    }
    std::mt19937_64 rng(options.seed * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(i) + 7);
    for (int a = 0; a < 2; ++a) {
      const kin::Chain& chain = model.arms[static_cast<size_t>(a)].chain;
      for (int k = 0; k < chain.dof(); ++k) {
        const auto& joint = chain.joints()[static_cast<size_t>(k)];
        const bool bounded = hasFiniteRange(joint);
        const double lo = bounded ? joint.lower : -M_PI, hi = bounded ? joint.upper : M_PI;
        q[a][k] = lo + (hi - lo) * unitUniform(rng);
      }
      chain.forward(q[a], pose[a]);
    }
    if (i % 2 == 1 && options.near_bias_steps > 0) {
      // Pull a random left sphere and a random right sphere toward each other (damped least
      // squares on their point Jacobians) until their gap falls below a random goal.
      const auto& left = model.arms[0];
      const auto& right = model.arms[1];
      if (!left.spheres.empty() && !right.spheres.empty()) {
        const auto& si = left.spheres[static_cast<size_t>(rng() % left.spheres.size())];
        const auto& sj = right.spheres[static_cast<size_t>(rng() % right.spheres.size())];
        const double goal = -0.01 + 0.07 * unitUniform(rng);
        for (int step = 0; step < options.near_bias_steps; ++step) {
          const Eigen::Vector3d pi = pose[0].frames[static_cast<size_t>(si.frame)] * si.center;
          const Eigen::Vector3d pj = pose[1].frames[static_cast<size_t>(sj.frame)] * sj.center;
          const double gap = (pi - pj).norm() - si.radius - sj.radius;
          if (gap < goal) break;
          // Both spheres move toward each other, each by half the step.
          const Eigen::Vector3d move = (pj - pi).normalized() * 0.5 * std::min(0.02, gap - goal + 1e-3);
          for (int a = 0; a < 2; ++a) {
            const auto& sphere = a == 0 ? si : sj;
            if (sphere.frame == 0) continue;
            const kin::Chain& chain = model.arms[static_cast<size_t>(a)].chain;
            jacobian.resize(3, sphere.frame);
            chain.pointJacobian(pose[a], sphere.frame, a == 0 ? pi : pj, jacobian);
            Eigen::Matrix3d gram = jacobian * jacobian.transpose();
            gram.diagonal().array() += 1e-4;
            q[a].head(sphere.frame) += jacobian.transpose() * gram.ldlt().solve(a == 0 ? move : Eigen::Vector3d(-move));
            q[a] = clampToLimits(chain, q[a]);
            chain.forward(q[a], pose[a]);
          }
        }
      }
    }
    for (int a = 0; a < 2; ++a) model.arms[static_cast<size_t>(a)].chain.forward(q[a], pose[a]);
    samples[static_cast<size_t>(i)] = {spheres.evaluate(pose[0], pose[1]).gap,
                                       truth.minimumDistance(pose[0], pose[1]).distance};
  });

  AuditResult r;
  r.configurations = n;
  r.near = options.near;
  for (int i = 0; i < n; ++i) {
    const Sample& s = samples[static_cast<size_t>(i)];
    const double excess = s.gap - s.distance;
    const bool near = s.distance < options.near;
    if (near) ++r.near_configurations;
    if (s.distance <= 0) ++r.collisions;
    if (s.gap <= 0) ++r.sphere_contacts;
    if (excess > options.tolerance) {
      ++r.violations;
      if (near) ++r.near_violations;
    }
    if (near) r.worst_near_excess = std::max(r.worst_near_excess, excess);
    if (excess > r.worst_excess) {
      r.worst_excess = excess;
      r.worst_index = i;
      r.worst_distance = s.distance;
      r.worst_gap = s.gap;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::string formatAudit(const AuditResult& r) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(2);
  out << "conservativeness audit: " << r.configurations << " random configurations in " << r.seconds << " s\n";
  out << "  near (true distance < " << 100 * r.near << " cm): " << r.near_configurations << ", mesh collisions: " << r.collisions
      << ", sphere contacts: " << r.sphere_contacts << "\n";
  out << "  violations (sphere gap > true distance + 0.1 mm): " << r.violations << " (" << r.near_violations
      << " near)\n";
  out << "  worst gap - distance: " << 1000 * r.worst_excess << " mm (configuration " << r.worst_index << ": gap "
      << 1000 * r.worst_gap << " mm, true distance " << 1000 * r.worst_distance << " mm)";
  if (std::isfinite(r.worst_near_excess)) out << ", worst near: " << 1000 * r.worst_near_excess << " mm";
  out << "\n";
  return out.str();
}

}  // namespace sg::sim
