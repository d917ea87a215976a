// The simulation of a one-arm robot (its model padded with the placeholder arm): the
// scenarios it has, a run into a body sphere that the guard stops and the nominal
// controller does not, and a sweep past it that the guard completes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "sphereguard/common/error.h"
#include "sphereguard/sim/scenario.h"
#include "sphereguard/sim/sequential_check.h"
#include "sphereguard/sim/sim_controller.h"
#include "sphereguard/sim/simulator.h"
#include "sphereguard/sim/trace.h"
#include "sim_fixtures.h"

namespace sg::sim {
namespace {

// The hand-built 7-DOF arm at the origin and a post of two body spheres in front of it.
config::ControlModel oneArmModel() {
  config::ControlModel model;
  model.robot_name = "test_one_arm";
  model.arms.push_back(test::makeTestArm("arm", {0, 0, 0}));
  for (double z : {0.25, 0.4}) {
    config::BodySphere post;
    post.link = "post";
    post.center = Eigen::Vector3d(0.4, 0.0, z);
    post.radius = 0.07;
    post.margin = 0.025;
    model.body.push_back(post);
  }
  model.body_links.push_back({"post", Eigen::Isometry3d::Identity()});
  model.controller.mode = config::ControllerMode::Guarded;
  config::padToTwoArms(model);
  return model;
}

double smallestSphereGap(const RunResult& run) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& sample : run.trace.samples) smallest = std::min(smallest, sample.sphere_gap);
  return smallest;
}

TEST(OneArmSimulation, ScenariosOfOneArm) {
  const config::ControlModel model = oneArmModel();
  ASSERT_TRUE(config::isPlaceholderArm(model.arms[1]));
  const ScenarioSet set(model, SimulationConfig{});
  EXPECT_TRUE(set.oneArm());
  EXPECT_EQ(set.home()[1].size(), 0);
  const std::vector<Scenario> standard = set.standardSet();
  ASSERT_EQ(standard.size(), 2u);
  EXPECT_EQ(standard[0].name, "sweep");
  EXPECT_EQ(standard[1].name, "toward_body");
  EXPECT_THROW(set.parse("same_target"), Error);
  EXPECT_THROW(set.parse("crossing:1"), Error);
  // Seeded and deterministic; every target's nominal path passes the post.
  const ScenarioSet again(model, SimulationConfig{});
  const std::vector<Scenario> batch = set.randomBatch(3, 4);
  const std::vector<Scenario> batch_again = again.randomBatch(3, 4);
  for (size_t i = 0; i < batch.size(); ++i) {
    EXPECT_EQ(batch[i].goals[0].waypoints.back(), batch_again[i].goals[0].waypoints.back());
    EXPECT_EQ(batch[i].home[1].size(), 0);
  }
}

TEST(OneArmSimulation, GuardStopsShortOfTheBodyWhereTheNominalRunGoesThrough) {
  const config::ControlModel model = oneArmModel();
  const ScenarioSet set(model, SimulationConfig{});
  const Simulator simulator(model, nullptr);
  SimulationOptions options;
  options.duration = 6.0;
  const Scenario into = set.towardBody();
  auto none = makeController(ControllerKind::None, model);
  auto guarded = makeController(ControllerKind::Guarded, model);
  const RunResult nominal = simulator.run(into, *none, options);
  const RunResult safe = simulator.run(into, *guarded, options);
  EXPECT_LT(smallestSphereGap(nominal), 0.0) << "the nominal run must enter the post's spheres";
  EXPECT_GE(smallestSphereGap(safe), -1e-9);
  EXPECT_FALSE(safe.metrics.arms[0].reached);
  for (const auto& sample : safe.trace.samples) EXPECT_EQ(sample.q[1].size(), 0);

  const Scenario sweep = set.sweep();
  const RunResult swept = simulator.run(sweep, *guarded, options);
  EXPECT_GE(smallestSphereGap(swept), -1e-9);
  EXPECT_TRUE(swept.metrics.arms[0].reached) << "sweep: the guard must not hold the arm where it can pass";
  EXPECT_EQ(sequentialOrder(simulator, model, sweep, options), SequentialOrder::Alone);
}

// The trace's CSV has the arm's columns only: nothing of the placeholder, and every row as
// wide as the header.
TEST(OneArmSimulation, TraceCsvHasNoPlaceholderColumns) {
  const config::ControlModel model = oneArmModel();
  const ScenarioSet set(model, SimulationConfig{});
  const Simulator simulator(model, nullptr);
  SimulationOptions options;
  options.duration = 0.5;
  auto guarded = makeController(ControllerKind::Guarded, model);
  const std::string csv = traceCsv(simulator.run(set.sweep(), *guarded, options).trace);
  std::istringstream lines(csv);
  std::string header, row;
  std::getline(lines, header);
  EXPECT_EQ(header.find(config::kPlaceholderArmName), std::string::npos) << header;
  EXPECT_EQ(header.rfind("t,arm_q1,", 0), 0u) << header;
  const auto columns = std::count(header.begin(), header.end(), ',');
  int rows = 0;
  while (std::getline(lines, row)) {
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), columns) << row;
    ++rows;
  }
  EXPECT_GT(rows, 10);
}

}  // namespace
}  // namespace sg::sim
