// A 50 Hz control loop around sphereguard's runtime controller.
//
//   runtime_loop [control_points.yaml] [--ticks N] [--no-sleep]
//
// With a control-point YAML (from `sphereguard export`) it drives that robot; without one
// it builds a tiny two-arm model in code. Each arm's hand is sent toward the other arm, so
// the controller has something to avoid; every tick prints the status and β_min.
// --no-sleep runs the ticks back to back (CI); otherwise the loop keeps the model's rate.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>
#include <string>
#include <thread>

#include <sphereguard/common/error.h>
#include <sphereguard/runtime/controller.h>

namespace {

using sg::runtime::kLeft;
using sg::runtime::kRight;

// Two 3-joint arms 0.6 m apart pointing forward (+x): yaw, pitch, yaw, one sphere per link.
sg::config::ControlModel tinyModel() {
  sg::config::ControlModel model;
  model.robot_name = "tiny_two_arm";
  for (const std::string side : {"left", "right"}) {
    std::vector<sg::kin::ChainJoint> joints;
    const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
    for (int k = 0; k < 3; ++k) {
      sg::kin::ChainJoint joint;
      joint.name = side + "_joint" + std::to_string(k + 1);
      joint.origin.translation() = Eigen::Vector3d(k == 0 ? 0.0 : 0.3, 0, 0);
      joint.axis = axes[k];
      joint.lower = -2.5;
      joint.upper = 2.5;
      joint.max_velocity = 1.5;
      joint.link = side + "_link" + std::to_string(k + 1);
      joints.push_back(joint);
    }
    Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
    mount.translation() = Eigen::Vector3d(0, side == "left" ? 0.3 : -0.3, 0);
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    tool.translation() = Eigen::Vector3d(0.2, 0, 0);
    sg::config::ArmModel arm;
    arm.name = side;
    arm.chain = sg::kin::Chain(side + "_base", mount, joints, side + "_link3", tool);
    for (int k = 1; k <= 3; ++k) {
      sg::config::ControlSphere sphere;
      sphere.link = side + "_link" + std::to_string(k);
      sphere.frame = k;
      sphere.center = Eigen::Vector3d(k == 3 ? 0.1 : 0.15, 0, 0);
      sphere.radius = 0.07;
      sphere.margin = 0.025;
      arm.spheres.push_back(sphere);
    }
    model.arms.push_back(arm);
  }
  return model;
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<std::string> yaml;
  int ticks = 200;
  bool sleep = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-sleep") == 0)
      sleep = false;
    else if (std::strcmp(argv[i], "--ticks") == 0 && i + 1 < argc)
      ticks = std::atoi(argv[++i]);
    else if (argv[i][0] != '-')
      yaml = argv[i];
    else {
      std::fprintf(stderr, "usage: %s [control_points.yaml] [--ticks N] [--no-sleep]\n", argv[0]);
      return 2;
    }
  }
  try {
    sg::runtime::Controller controller(yaml ? sg::runtime::ControllerModel::fromYaml(*yaml)
                                            : sg::runtime::ControllerModel(tinyModel()));
    const sg::runtime::ControllerModel& model = controller.model();
    sg::runtime::Input input = controller.makeInput();
    sg::runtime::Output output = controller.makeOutput();
    // Start in the middle of every joint range, hands sent toward each other.
    for (int a = 0; a < 2; ++a) {
      const auto& arm = model.arm(a);
      for (int k = 0; k < arm.chain.dof(); ++k)
        input.arms[static_cast<size_t>(a)].q[k] =
            std::isfinite(arm.lower[k] + arm.upper[k]) ? 0.5 * (arm.lower[k] + arm.upper[k]) : 0.0;
    }
    input.arms[kLeft].twist << 0.05, -0.15, 0, 0, 0, 0;
    input.arms[kRight].twist << 0.05, 0.15, 0, 0, 0, 0;

    const auto period = std::chrono::duration<double>(model.dt());
    auto next = std::chrono::steady_clock::now();
    int collisions = 0;
    for (int tick = 0; tick < ticks; ++tick) {
      const sg::runtime::Status status = controller.update(input, output);
      collisions += status == sg::runtime::Status::PredictedCollision;
      std::printf("tick %4d  %-19s beta_min %8.4f  v %.4f  s %.3f / %.3f%s\n", tick, sg::runtime::statusName(status),
                  output.diagnostics.beta_min, output.diagnostics.repulsive_speed, output.diagnostics.arms[kLeft].s,
                  output.diagnostics.arms[kRight].s, output.diagnostics.guard_acted ? "  guard" : "");
      // The "robot": integrate the command (a real loop sends output.qdot to the drives).
      for (int a = 0; a < 2; ++a) input.arms[static_cast<size_t>(a)].q += model.dt() * output.qdot[static_cast<size_t>(a)];
      if (sleep) {
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
        std::this_thread::sleep_until(next);
      }
    }
    std::printf("%d ticks, %d with a predicted collision\n", ticks, collisions);
    return collisions == 0 ? 0 : 1;
  } catch (const sg::Error& error) {
    // The kind says what to do: a file the controller cannot use (ControlYaml, Io) means
    // re-export it; anything else is a bug to report.
    std::fprintf(stderr, "error (%s): %s\n", std::string(sg::errorKindName(error.kind())).c_str(), error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 1;
  }
}
