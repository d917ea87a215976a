// 'sphereguard make-demo-robot': writes the project's demo dual-arm robot (URDF + binary
// STL meshes). The committed meshes/demo_dual_arm/ is this command's output; a test checks
// that they agree byte for byte.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "sphereguard/cli/commands.h"
#include "sphereguard/common/error.h"
#include "sphereguard/robot/demo_robot.h"

namespace sg::cli {

void registerMakeDemoRobotCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "make-demo-robot",
      "Write the demo robot: a torso with two mirror-image 7-DOF arms (URDF + STL meshes)");
  cmd->footer(
      "\nWrites DIR/demo_dual_arm.urdf and DIR/meshes/<link>.stl (closed binary STL, metres,\n"
      "link frames). The output is the same bytes on every run; meshes/demo_dual_arm/ in the\n"
      "repository is exactly this command's output. configs/demo.yaml is its robot config.\n\n"
      "--variant torso-twin writes sg_torso_twin instead (default DIR meshes/sg_torso_twin): the\n"
      "same arms built as other vendors build robots, for trying the tool on a robot nobody\n"
      "configured: arms on a revolute torso joint, sides named by suffix (link1_l, joint1_r),\n"
      "fingers on prismatic joints, and a torso mesh open at the bottom. It has no config.\n\n"
      "Example:\n"
      "  sphereguard make-demo-robot --variant torso-twin --out /tmp/twin\n"
      "  sphereguard fit --urdf /tmp/twin/sg_torso_twin.urdf --out /tmp/twin_fit");
  auto out_dir = std::make_shared<std::string>();
  auto variant = std::make_shared<std::string>("standard");
  cmd->add_option("--out", *out_dir, "Output folder (created if missing; default meshes/<robot name>)");
  cmd->add_option("--variant", *variant, "standard (the demo) or torso-twin")
      ->check(CLI::IsMember({"standard", "torso-twin"}))
      ->capture_default_str();
  cmd->callback([out_dir, variant] {
    const auto kind = *variant == "torso-twin" ? robot::DemoVariant::TorsoTwin : robot::DemoVariant::Standard;
    const std::string name = kind == robot::DemoVariant::TorsoTwin ? "sg_torso_twin" : "demo_dual_arm";
    const std::string out = out_dir->empty() ? "meshes/" + name : *out_dir;
    const auto written = robot::writeDemoRobot(out, kind);
    for (const auto& path : written) std::cout << "wrote " << path.string() << "\n";
    std::cout << name << ": " << written.size() - 1 << " meshes; URDF " << written.front().string() << "\n";
  });
}

}  // namespace sg::cli
