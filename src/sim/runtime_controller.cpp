#include "sphereguard/sim/runtime_controller.h"

#include "sphereguard/runtime/controller.h"

namespace sg::sim {

struct RuntimeController::State {
  runtime::Controller controller;
  runtime::Input input;
  runtime::Output output;
  explicit State(runtime::ControllerModel model)
      : controller(std::move(model)), input(controller.makeInput()), output(controller.makeOutput()) {}
};

namespace {
config::ControlModel withMode(config::ControlModel model, config::ControllerMode mode) {
  model.controller.mode = mode;
  return model;
}
}  // namespace

RuntimeController::RuntimeController(const config::ControlModel& model, config::ControllerMode mode)
    : state_(std::make_unique<State>(runtime::ControllerModel(withMode(model, mode)))),
      kind_(mode == config::ControllerMode::Paper ? ControllerKind::Paper : ControllerKind::Guarded) {}

RuntimeController::~RuntimeController() = default;

void RuntimeController::step(const std::array<ArmTickState, 2>& arms, ControllerOutput& out) {
  for (int a = 0; a < 2; ++a) {
    state_->input.arms[a].q = arms[a].q;
    state_->input.arms[a].twist = arms[a].planned;
    state_->input.arms[a].goal_distance = arms[a].goal_distance;
  }
  const runtime::Status status = state_->controller.update(state_->input, state_->output);
  const runtime::Output& o = state_->output;
  for (int a = 0; a < 2; ++a) {
    out.qdot[a] = o.qdot[a];
    out.scale[a] = o.diagnostics.arms[a].s;
  }
  out.beta_min = o.diagnostics.beta_min;
  out.repulsive_speed = o.diagnostics.repulsive_speed;
  out.gamma = std::max(o.diagnostics.arms[0].gamma, o.diagnostics.arms[1].gamma);
  out.status = status;
}

}  // namespace sg::sim
