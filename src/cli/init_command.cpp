// `sphereguard init ROBOT.urdf --out configs/NAME.yaml`: a commented robot config from what
// sphereguard finds in the URDF (arms named as the robot names them, tool frames, the links
// fitted as body links, a home pose that repels nowhere, the default margins), for the user
// to edit. Every value it writes is one the other commands would have chosen without it.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "sphereguard/cli/commands.h"
#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/model/robot_source.h"
#include "sphereguard/robot/robot_model.h"
#include "sphereguard/sim/robot_config_draft.h"

namespace sg::cli {
namespace {

namespace fs = std::filesystem;

struct InitOptions {
  std::string urdf, out;
  std::vector<std::string> package_dirs;
  bool force = false;
};

void runInit(const InitOptions& options) {
  if (fs::exists(options.out) && !options.force)
    throw Error(ErrorKind::Usage, "--out", options.out, "exists (give --force to overwrite it)");
  robot::LoadOptions load;
  load.package_dirs = model::parsePackageDirs(options.package_dirs);
  const robot::RobotModel model = robot::RobotModel::load(options.urdf, load);
  const sim::RobotConfigDraft draft = sim::draftRobotConfig(
      model, options.urdf, model::pathRecordedIn(options.urdf, fs::path(options.out).parent_path()), options.out);
  writeFileAtomically(options.out, draft.text);
  std::cout << "wrote " << options.out << ": " << draft.arms.size() << " arm(s)";
  for (const auto& arm : draft.arms) std::cout << " " << arm.spec.name << " (" << arm.spec.base << " -> " << arm.spec.tip << ")";
  std::cout << ", " << draft.body_links.size() << " body link(s)" << (draft.home ? ", home pose: " + draft.home->note : "")
            << "\n";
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
