#pragma once
// The two baselines the runtime controller is compared with: `none` (nominal tracking,
// no avoidance) and a classic artificial potential field.
#include <set>
#include <string>
#include <utility>

#include "sphereguard/sim/sim_controller.h"

namespace sg::sim {

// q̇ = J_e⁺ ẋ_o per arm: what the arms do with no collision avoidance at all.
class NominalController final : public SimController {
 public:
  explicit NominalController(double damping) : damping_(damping) {}
  ControllerKind kind() const override { return ControllerKind::None; }
  void step(const std::array<ArmTickState, 2>& arms, ControllerOutput& out) override;

 private:
  double damping_;
};

// Khatib-style potential field: the attractive part is the planner's capped P twist
// (gradient of ½k‖x − x_t‖²) through J_e⁺; every left×right sphere pair with gap d < d₀
// adds the negative gradient of ½η(1/d − 1/d₀)², a force η(1/d − 1/d₀)/d² along the
// centers' line, mapped into each arm's joints by the control point's J_cᵀ. Summing
// forces with no notion of the plan is what makes it stall and oscillate in local minima.
class PotentialFieldController final : public SimController {
 public:
  PotentialFieldController(const config::ControlModel& model, ApfParameters parameters);
  ControllerKind kind() const override { return ControllerKind::Apf; }
  void step(const std::array<ArmTickState, 2>& arms, ControllerOutput& out) override;

 private:
  const config::ControlModel* model_;
  ApfParameters parameters_;
  double damping_;
  std::set<std::pair<std::string, std::string>> ignored_;
};

}  // namespace sg::sim
