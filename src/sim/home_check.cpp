#include "sphereguard/sim/home_check.h"

#include <cstdio>

#include "sphereguard/runtime/controller.h"

namespace sg::sim {
namespace {

// One end of a pair: an arm sphere (world center from the controller's last tick) or a
// static body sphere.
struct PairEnd {
  std::string label;  // "left sphere 3 (link left_link4)", "body sphere 0 (link torso)"
  Eigen::Vector3d center;
  double radius = 0;
};

PairEnd endOf(const runtime::Controller& controller, int arm, int sphere) {
  const auto index = static_cast<size_t>(sphere);
  if (arm == runtime::kBodyArm) {
    const runtime::ModelBodySphere& b = controller.model().body()[index];
    return {"body sphere " + std::to_string(sphere) + " (link " + b.link + ")", b.center, b.radius};
  }
  const runtime::ModelArm& a = controller.model().arm(arm);
  return {a.name + " sphere " + std::to_string(sphere) + " (link " + a.spheres[index].link + ")",
          controller.workspace().arms[static_cast<size_t>(arm)].centers.col(sphere), a.spheres[index].radius};
}

}  // namespace

std::optional<HomeRepulsion> repulsionAtHome(const config::ControlModel& model, const ScenarioSet& scenarios) {
  runtime::Controller controller{runtime::ControllerModel(model)};
  runtime::Input input = controller.makeInput();
  for (int a = 0; a < runtime::kArmCount; ++a) input.arms[a].q = scenarios.home()[static_cast<size_t>(a)];
  const runtime::Output output = controller.update(input);
  const runtime::Diagnostics& d = output.diagnostics;
  if (!(d.beta_min < 1)) return std::nullopt;
  const PairEnd a = endOf(controller, d.pair.arm_a, d.pair.sphere_a);
  const PairEnd b = endOf(controller, d.pair.arm_b, d.pair.sphere_b);
  HomeRepulsion r;
  r.beta = d.beta_min;
  r.gap = (a.center - b.center).norm() - a.radius - b.radius;
  r.sphere_a = a.label;
  r.sphere_b = b.label;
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
