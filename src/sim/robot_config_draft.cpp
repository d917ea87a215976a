#include "sphereguard/sim/robot_config_draft.h"

#include <cstdio>
#include <set>

#include "sphereguard/common/error.h"
#include "sphereguard/fit/robot_fitter.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/sim/coarse_sphere_model.h"

namespace sg::sim {
namespace {

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", value);
  std::string s = buffer;
  if (s == "-0.000") s = "0.000";
  return s;
}

std::string list(const std::vector<std::string>& names) {
  std::string out = "[";
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out + "]";
}

std::string configText(const robot::RobotModel& model, const std::string& source, const std::string& urdf_recorded,
                       const std::vector<robot::NamedArm>& arms, const std::vector<std::string>& body_links,
                       const std::optional<HomeSearch>& home) {
  std::string out;
  out += "# Robot config for " + model.name() + ", written by `sphereguard init` from " + source + ".\n";
  out += "# Every value is what sphereguard chose without a config; edit what you know better.\n";
  out += "# The format: the top of src/robot/robot_config.h.\n";
  out += "robot: " + model.name() + "\n";
  out += "urdf: " + urdf_recorded + "\n\n";
  out += "geometry: collision            # collision | visual: what the spheres must cover\n\n";
  out += "# Arms (chains of >= 6 movable joints), named from the link and joint names, else by\n";
  out += "# side (REP 103: +y is left); tool: the frame the planner drives (\"\" = the tip).\n";
  out += "arms:\n";
  for (const auto& arm : arms) {
    out += "  # " + arm.spec.name + ": " + arm.evidence + "\n";
    out += "  " + arm.spec.name + ": {base: " + arm.spec.base + ", tip: " + arm.spec.tip +
           (arm.spec.tool.empty() ? "" : ", tool: " + arm.spec.tool) + "}\n";
  }
  out += "\n# Links with geometry outside the arms' chains, fitted on their own: static body spheres,\n";
  out += "# or riding on the arm frame they hang from (fingers). Move one to exclude_links to leave\n";
  out += "# it unfitted (a pedestal the arms cannot reach).\n";
  out += "body_links: " + list(body_links) + "\n";
  out += "exclude_links: []\n\n";
  out += "repulsion_threshold: 0.05      # rho [m]: repulsion starts at this surface distance\n";
  out += "# margin: 0.025                # default sphere margin [m] (rho / 2); link_margins: {LINK: m}\n";
  out += "# acceleration_limits: 8       # [rad/s^2] every arm joint, or {joint: limit}; default v_max / 0.25 s\n\n";
  out += "fit: {spheres_per_arm: 10, seed: 1}   # or spheres_per_link, spheres_total, tolerance\n\n";
  out += "controller: {rate_hz: 50, v_max: 0.25, alpha: 6, damping: 0.05, mode: guarded, beta_guard: 0.3,\n";
  out += "             guard_clearance: 0.01}\n";
  if (home) {
    out += "\n# Home pose (simulation): " + home->note + ",\n";
    out += "# found on coarse mesh-slice spheres of the arms (4 per link): no arm pair within its\n";
    out += "# influence there, tools in front of the shoulders. Check it against the body after fitting.\n";
    out += "simulation:\n  home:\n";
    for (size_t a = 0; a < 2; ++a) {
      std::string values;
      for (int k = 0; k < home->home[a].size(); ++k) values += (k ? ", " : "") + number(home->home[a][k]);
      out += "    " + arms[a].spec.name + ": [" + values + "]\n";
    }
  }
  return out;
}

}  // namespace

RobotConfigDraft draftRobotConfig(const robot::RobotModel& model, const std::string& source,
                                  const std::string& urdf_recorded, const std::string& config_label) {
  RobotConfigDraft draft;
  draft.arms = robot::proposeNamedArms(model);
  if (draft.arms.empty())
    throw Error(ErrorKind::Arm, source, "arms", "no chain of >= 6 movable joints found: write the arms by hand");

  std::set<std::string> in_arms;
  for (const auto& arm : draft.arms)
    for (const auto& link : fit::armBodies(model, arm.spec.base, arm.spec.tip)) in_arms.insert(link);
  draft.body_links = fit::bodiesOutsideArms(model, in_arms, robot::GeometryKind::Collision);

  if (draft.arms.size() == 2) {
    const std::vector<robot::ArmSpec> specs{draft.arms[0].spec, draft.arms[1].spec};
    const config::ControlModel coarse = coarseSphereModel(model, specs, robot::GeometryKind::Collision, 4);
    draft.home = searchHomePose(coarse, {std::nullopt, std::nullopt});
  }
  draft.text = configText(model, source, urdf_recorded, draft.arms, draft.body_links, draft.home);
  // What init writes must read back as a valid config of this robot.
  const robot::RobotConfig check = robot::parseRobotConfig(draft.text, config_label);
  robot::checkRobotConfigAgainst(check, model);
  return draft;
}

}  // namespace sg::sim
