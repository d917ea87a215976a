// `sphereguard init ROBOT.urdf --out configs/NAME.yaml`: a commented robot config from what
// sphereguard finds in the URDF (arms named as the robot names them, tool frames, the links
// fitted as body links, a home pose that repels nowhere, the default margins), for the user
// to edit. Every value it writes is one the other commands would have chosen without it.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "cli/commands.h"
#include "cli/console.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "fit/robot_fitter.h"
#include "model/robot_source.h"
#include "robot/arm_naming.h"
#include "robot/robot_config.h"
#include "robot/robot_model.h"
#include "sim/coarse_sphere_model.h"
#include "sim/home_search.h"

namespace sg::cli {
namespace {

namespace fs = std::filesystem;

struct InitOptions {
  std::string urdf, out;
  std::vector<std::string> package_dirs;
  bool force = false;
};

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

std::string configText(const InitOptions& options, const robot::RobotModel& model, const std::vector<robot::NamedArm>& arms,
                       const std::vector<std::string>& body_links, const std::optional<sim::HomeSearch>& home) {
  std::string out;
  out += "# Robot config for " + model.name() + ", written by `sphereguard init` from " + options.urdf + ".\n";
  out += "# Every value is what sphereguard chose without a config; edit what you know better.\n";
  out += "# The format: the top of src/robot/robot_config.h.\n";
  out += "robot: " + model.name() + "\n";
  out += "urdf: " + model::pathRecordedIn(options.urdf, fs::path(options.out).parent_path()) + "\n\n";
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

void runInit(const InitOptions& options) {
  if (fs::exists(options.out) && !options.force)
    throw Error(ErrorKind::Usage, "--out", options.out, "exists (give --force to overwrite it)");
  robot::LoadOptions load;
  load.package_dirs = model::parsePackageDirs(options.package_dirs);
  const robot::RobotModel model = robot::RobotModel::load(options.urdf, load);
  const auto arms = robot::proposeNamedArms(model);
  if (arms.empty())
    throw Error(ErrorKind::Arm, options.urdf, "arms", "no chain of >= 6 movable joints found: write the arms by hand");

  std::set<std::string> in_arms;
  for (const auto& arm : arms)
    for (const auto& link : fit::armBodies(model, arm.spec.base, arm.spec.tip)) in_arms.insert(link);
  const std::vector<std::string> body_links = fit::bodiesOutsideArms(model, in_arms, robot::GeometryKind::Collision);

  std::optional<sim::HomeSearch> home;
  if (arms.size() == 2) {
    std::vector<robot::ArmSpec> specs{arms[0].spec, arms[1].spec};
    config::ControlModel coarse = sim::coarseSphereModel(model, specs, robot::GeometryKind::Collision, 4);
    home = sim::searchHomePose(coarse, {std::nullopt, std::nullopt});
  }
  const std::string text = configText(options, model, arms, body_links, home);
  // What init writes must read back as a valid config of this robot.
  const robot::RobotConfig check = robot::parseRobotConfig(text, options.out);
  robot::checkRobotConfigAgainst(check, model);
  writeFileAtomically(options.out, text);
  std::cout << "wrote " << options.out << ": " << arms.size() << " arm(s)";
  for (const auto& arm : arms) std::cout << " " << arm.spec.name << " (" << arm.spec.base << " -> " << arm.spec.tip << ")";
  std::cout << ", " << body_links.size() << " body link(s)" << (home ? ", home pose: " + home->note : "") << "\n";
}

}  // namespace

void registerInitCommand(CLI::App& app) {
  auto options = std::make_shared<InitOptions>();
  auto* cmd = app.add_subcommand("init", "Write a commented robot config from what sphereguard finds in a URDF");
  cmd->description(
      "Write a robot config (configs/*.yaml) for a robot sphereguard has not seen: the arms it\n"
      "proposes and how it named them, their tool frames, the links fitted as body links, a home\n"
      "pose where no sphere pair repels (two arms), and the default margins and controller.\n"
      "Edit it, then give it to fit with --config.\n\n"
      "Example:\n"
      "  sphereguard init robots/dual_ur10e.urdf --out configs/my_ur10e.yaml");
  cmd->add_option("urdf", options->urdf, "The robot's URDF")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out, "The config to write (atomically)")->required();
  cmd->add_option("--package-dir", options->package_dirs, "Where a ROS package lives: PKG=DIR (repeatable)");
  cmd->add_flag("--force", options->force, "Overwrite --out when it exists");
  cmd->callback([options] { runInit(*options); });
}

}  // namespace sg::cli
