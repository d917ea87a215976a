#include "sim/home_check.h"

#include <cstdio>

#include "runtime/controller.h"

namespace sg::sim {
namespace {

std::string describe(const runtime::ControllerModel& model, int arm, int sphere) {
  if (arm == runtime::kBodyArm)
    return "body sphere " + std::to_string(sphere) + " (link " + model.body()[static_cast<size_t>(sphere)].link + ")";
  const auto& a = model.arm(arm);
  return a.name + " sphere " + std::to_string(sphere) + " (link " + a.spheres[static_cast<size_t>(sphere)].link + ")";
}

Eigen::Vector3d centerOf(const runtime::Controller& controller, int arm, int sphere) {
  if (arm == runtime::kBodyArm) return controller.model().body()[static_cast<size_t>(sphere)].center;
  return controller.workspace().arms[static_cast<size_t>(arm)].centers.col(sphere);
}

double radiusOf(const runtime::ControllerModel& model, int arm, int sphere) {
  if (arm == runtime::kBodyArm) return model.body()[static_cast<size_t>(sphere)].radius;
  return model.arm(arm).spheres[static_cast<size_t>(sphere)].radius;
}

}  // namespace

std::optional<HomeRepulsion> repulsionAtHome(const config::ControlModel& model, const ScenarioSet& scenarios) {
  runtime::Controller controller{runtime::ControllerModel(model)};
  runtime::Input input = controller.makeInput();
  for (int a = 0; a < runtime::kArmCount; ++a) input.arms[a].q = scenarios.home()[static_cast<size_t>(a)];
  const runtime::Output output = controller.update(input);
  const runtime::Diagnostics& d = output.diagnostics;
  if (!(d.beta_min < 1)) return std::nullopt;
  const runtime::SpherePair& p = d.pair;
  const runtime::ControllerModel& m = controller.model();
  HomeRepulsion r;
  r.beta = d.beta_min;
  r.gap = (centerOf(controller, p.arm_a, p.sphere_a) - centerOf(controller, p.arm_b, p.sphere_b)).norm() -
          radiusOf(m, p.arm_a, p.sphere_a) - radiusOf(m, p.arm_b, p.sphere_b);
  r.sphere_a = describe(m, p.arm_a, p.sphere_a);
  r.sphere_b = describe(m, p.arm_b, p.sphere_b);
  return r;
}

std::string homeRepulsionWarning(const HomeRepulsion& repulsion) {
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, "beta %.3g, sphere gap %.1f mm", repulsion.beta, repulsion.gap * 1000);
  const std::string pair = "at the home pose " + repulsion.sphere_a + " and " + repulsion.sphere_b;
  // Overlapping spheres are no margin question: the controller drops the plan and only repels.
  if (repulsion.gap <= 0)
    return pair + " overlap (" + numbers + "): the controller predicts a collision before anything moves and only "
           "repels; add the link pair to ignored_pairs of the control-point YAML or move the home pose (simulation.home)";
  return pair + " are inside their influence (" + numbers + "): the controller repels before anything moves; "
         "lower those links' margins (link_margins in the config) or move the home pose (simulation.home)";
}

}  // namespace sg::sim
