#include "sphereguard/sim/baseline_controllers.h"

#include "sphereguard/runtime/formulas.h"

#include <algorithm>
#include <limits>

namespace sg::sim {

Eigen::VectorXd dampedPseudoInverseSolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& x, double damping) {
  // The runtime's solve (runtime/formulas.h), so that the baselines track a plan exactly as
  // the controllers under test do.
  const runtime::TipJacobian tip_jacobian = jacobian;
  const runtime::Twist twist = x;
  runtime::GramFactor<6> factor;
  runtime::JointVector solution;
  runtime::dampedLeastSquares<6>(tip_jacobian, twist, damping, factor, solution);
  return solution;
}

void NominalController::step(const std::array<ArmTickState, 2>& arms, ControllerOutput& out) {
  for (int a = 0; a < 2; ++a) out.qdot[a] = dampedPseudoInverseSolve(arms[a].tip_jacobian, arms[a].planned, damping_);
  out.status = runtime::Status::Ok;
}

PotentialFieldController::PotentialFieldController(const config::ControlModel& model, ApfParameters parameters)
    : model_(&model), parameters_(parameters), damping_(model.controller.damping) {
  for (const auto& pair : model.ignored_pairs) {
    ignored_.insert({pair.link_a, pair.link_b});
    ignored_.insert({pair.link_b, pair.link_a});
  }
}

void PotentialFieldController::step(const std::array<ArmTickState, 2>& arms, ControllerOutput& out) {
  for (int a = 0; a < 2; ++a) out.qdot[a] = dampedPseudoInverseSolve(arms[a].tip_jacobian, arms[a].planned, damping_);
  const auto& left = model_->arms[0];
  const auto& right = model_->arms[1];
  const double d0 = parameters_.influence;
  int active = 0;
  double closest = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd jacobian;
  for (const auto& si : left.spheres) {
    const Eigen::Vector3d pi = arms[0].pose.frames[static_cast<size_t>(si.frame)] * si.center;
    for (const auto& sj : right.spheres) {
      if (ignored_.count({si.link, sj.link})) continue;
      const Eigen::Vector3d pj = arms[1].pose.frames[static_cast<size_t>(sj.frame)] * sj.center;
      const Eigen::Vector3d between = pi - pj;
      const double norm = between.norm();
      const double gap = norm - si.radius - sj.radius;
      closest = std::min(closest, gap);
      if (gap >= d0 || norm < 1e-12) continue;
      ++active;
      const double d = std::max(gap, parameters_.min_distance);
      const double magnitude = parameters_.eta * (1.0 / d - 1.0 / d0) / (d * d);
      const Eigen::Vector3d force = magnitude * between / norm;  // pushes the left point away from the right
      if (si.frame > 0) {
        jacobian.resize(3, si.frame);
        left.chain.pointJacobian(arms[0].pose, si.frame, pi, jacobian);
        out.qdot[0].head(si.frame) += jacobian.transpose() * force;
      }
      if (sj.frame > 0) {
        jacobian.resize(3, sj.frame);
        right.chain.pointJacobian(arms[1].pose, sj.frame, pj, jacobian);
        out.qdot[1].head(sj.frame) -= jacobian.transpose() * force;
      }
    }
  }
  out.status = active > 0 ? runtime::Status::Repulsing : runtime::Status::Ok;
}

}  // namespace sg::sim
