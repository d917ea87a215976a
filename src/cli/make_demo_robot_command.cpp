// 'sphereguard make-demo-robot': writes the project's demo dual-arm robot (URDF + binary
// STL meshes). The committed meshes/demo_dual_arm/ is this command's output; a test checks
// that they agree byte for byte.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "common/error.h"
#include "robot/demo_robot.h"

namespace sg::cli {

void registerMakeDemoRobotCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "make-demo-robot",
      "Write the demo robot: a torso with two mirror-image 7-DOF arms (URDF + STL meshes)");
  cmd->footer(
      "\nWrites DIR/demo_dual_arm.urdf and DIR/meshes/<link>.stl (closed binary STL, metres,\n"
      "link frames). The output is the same bytes on every run; meshes/demo_dual_arm/ in the\n"
      "repository is exactly this command's output. configs/demo.yaml is its robot config.");
  auto out_dir = std::make_shared<std::string>("meshes/demo_dual_arm");
  cmd->add_option("--out", *out_dir, "Output folder (created if missing)")->capture_default_str();
  cmd->callback([out_dir] {
    if (out_dir->empty()) throw Error(ErrorKind::Usage, "make-demo-robot: --out: must not be empty");
    const auto written = robot::writeDemoRobot(*out_dir);
    for (const auto& path : written) std::cout << "wrote " << path.string() << "\n";
    std::cout << "demo_dual_arm: " << written.size() - 1 << " meshes; URDF " << written.front().string() << "\n";
  });
}

}  // namespace sg::cli
