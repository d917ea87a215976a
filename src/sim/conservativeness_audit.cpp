#include "sim/conservativeness_audit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include "sim/sphere_gap.h"

namespace sg::sim {
namespace {

double unitUniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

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
  auto work = [&](int first, int stride) {
    std::array<kin::ChainPose, 2> pose;
    std::array<Eigen::VectorXd, 2> q;
    for (int a = 0; a < 2; ++a) {
      pose[a].resize(model.arms[static_cast<size_t>(a)].chain.dof());
      q[a].resize(model.arms[static_cast<size_t>(a)].chain.dof());
    }
    for (int i = first; i < n; i += stride) {
      std::mt19937_64 rng(options.seed * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(i) + 7);
      for (int a = 0; a < 2; ++a) {
        const kin::Chain& chain = model.arms[static_cast<size_t>(a)].chain;
        for (int k = 0; k < chain.dof(); ++k) {
          const auto& joint = chain.joints()[static_cast<size_t>(k)];
          const bool bounded = joint.type != kin::JointType::Continuous && std::isfinite(joint.lower) &&
                               std::isfinite(joint.upper) && joint.upper > joint.lower;
          const double lo = bounded ? joint.lower : -M_PI, hi = bounded ? joint.upper : M_PI;
          q[a][k] = lo + (hi - lo) * unitUniform(rng);
        }
        chain.forward(q[a], pose[a]);
      }
      samples[static_cast<size_t>(i)] = {spheres.evaluate(pose[0], pose[1]).gap,
                                         truth.minimumDistance(pose[0], pose[1]).distance};
    }
  };
  const int threads = std::max(1, options.threads);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
  work(0, threads);
  for (auto& t : pool) t.join();

  AuditResult r;
  r.configurations = n;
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
  out << "  near (true distance < 5 cm): " << r.near_configurations << ", mesh collisions: " << r.collisions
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
