// TEMPORARY probe (to be deleted).
#include <gtest/gtest.h>
#include <iostream>
#include "robot/robot_config.h"
#include "sim/coarse_sphere_model.h"
#include "sim/scenario.h"
#include "sim/simulator.h"
#include "support/test_support.h"
using namespace sg;
using namespace sg::sim;
TEST(Probe, Demo) {
  auto robot = robot::RobotModel::load(test::demoUrdf());
  auto cfg = robot::loadRobotConfig(test::sourceDir() / "configs/demo.yaml");
  auto model = coarseSphereModel(robot, cfg.arms, cfg.geometry, 4, 0.05);
  MeshGroundTruth truth(robot, model, cfg.geometry);
  for (auto& b : truth.bodies()) std::cout << b.arm << " " << b.frame << " " << b.link << " tris " << b.mesh.triangles.size() << "\n";
  ScenarioSet set(model, parseSimulationConfig(cfg.simulation_yaml, "demo"));
  for (int a = 0; a < 2; ++a) std::cout << "home tool " << set.homeTool()[a].translation().transpose() << "\n";
  Simulator sim(model, &truth);
  SimulationOptions o;
  for (auto& s : set.standardSet()) {
    std::cout << s.name << " targets " << s.goals[0].waypoints.back().transpose() << " | " << s.goals[1].waypoints.back().transpose() << "\n";
    for (auto kind : kAllControllers) {
      auto c = makeController(kind, model);
      auto r = sim.run(s, *c, o);
      std::cout << formatRunMetrics(r.metrics);
      if (kind == ControllerKind::None) {
        auto& last = r.trace.samples.back();
        std::cout << " final ee " << last.ee[0].transpose() << " | " << last.ee[1].transpose() << " q " << last.q[0].transpose() << "\n";
      }
    }
  }
}
