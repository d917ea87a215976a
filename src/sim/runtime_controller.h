#pragma once
// The runtime library's controller (modes paper and guarded) behind the simulation's
// controller interface, used exactly as a user's control loop would use it.
#include <memory>

#include "sphereguard/sim/sim_controller.h"

namespace sg::runtime {
class Controller;
}

namespace sg::sim {

class RuntimeController final : public SimController {
 public:
  // `mode` overrides model.controller.mode; every other parameter is the model's.
  RuntimeController(const config::ControlModel& model, config::ControllerMode mode);
  ~RuntimeController() override;
  ControllerKind kind() const override { return kind_; }
  void step(const std::array<ArmTickState, 2>& arms, ControllerOutput& out) override;

 private:
  struct State;
  std::unique_ptr<State> state_;
  ControllerKind kind_;
};

}  // namespace sg::sim
