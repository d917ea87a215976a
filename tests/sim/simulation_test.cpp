// Planner, simulator, metrics, scenarios and config on a hand-built two-arm robot.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sphereguard/common/error.h"
#include "sphereguard/runtime/segment_distance.h"
#include "sphereguard/sim/baseline_controllers.h"
#include "sphereguard/sim/home_check.h"
#include "sphereguard/sim/home_search.h"
#include "sphereguard/sim/mesh_ground_truth.h"
#include "sphereguard/sim/sequential_check.h"
#include "sphereguard/sim/metrics.h"
#include "sphereguard/sim/validation.h"
#include "sphereguard/sim/scenario.h"
#include "sphereguard/sim/simulation_config.h"
#include "sphereguard/sim/simulator.h"
#include "sphereguard/sim/sphere_gap.h"
#include "sim_fixtures.h"

namespace sg::sim {
namespace {

Eigen::Isometry3d toolAt(const config::ArmModel& arm, const Eigen::VectorXd& q) {
  kin::ChainPose pose(arm.chain.dof());
  arm.chain.forward(q, pose);
  return pose.tip;
}

// Arms 3 m apart never interact: each converges to a reachable pose like a free arm.
TEST(Planner, ConvergesOnAFreeArm) {
  const config::ControlModel model = test::makeTestModel(3.0);
  Scenario s;
  s.name = "free";
  Eigen::VectorXd home(7), goal(7);
  home << 0.2, 0.5, 0.1, 0.9, 0.0, 0.6, 0.0;
  goal << -0.4, 0.8, -0.3, 0.5, 0.4, 0.9, 0.3;
  for (int a = 0; a < 2; ++a) {
    s.home[a] = home;
    const Eigen::Isometry3d target = toolAt(model.arms[a], goal);
    s.goals[a].waypoints = {target.translation()};
    s.goals[a].orientation = target.linear();
  }
  const double start_error = (toolAt(model.arms[0], home).translation() - s.goals[0].waypoints[0]).norm();
  ASSERT_GT(start_error, 0.1);
  const Simulator simulator(model, nullptr);
  NominalController none(model.controller.damping);
  SimulationOptions options;
  options.duration = 15;
  const RunResult r = simulator.run(s, none, options);
  for (int a = 0; a < 2; ++a) {
    EXPECT_TRUE(r.metrics.arms[a].reached) << "final error " << r.metrics.arms[a].final_error;
    EXPECT_LT(r.metrics.arms[a].final_error, options.planner.tolerance);
    // Never faster than the speed cap allows (plus one tick), and not absurdly slower.
    EXPECT_GE(r.metrics.arms[a].time_to_target, start_error / options.planner.max_speed - 0.05);
    EXPECT_LT(r.metrics.arms[a].time_to_target, 3 * start_error / options.planner.max_speed + 3);
    EXPECT_GE(r.metrics.arms[a].path_length, start_error - options.planner.tolerance);
    EXPECT_EQ(r.metrics.arms[a].stalls, 0);
  }
  // The planned speed respects the cap on every tick.
  for (const auto& sample : r.trace.samples)
    for (int a = 0; a < 2; ++a) EXPECT_LE(sample.planned_speed[a], options.planner.max_speed + 1e-12);
  EXPECT_TRUE(std::isinf(r.metrics.min_distance));  // no ground truth given
  EXPECT_GT(r.metrics.min_sphere_gap, 2.0);
  // Early stop once both settled.
  EXPECT_LT(r.metrics.duration, options.duration);
}

TEST(Planner, FollowsWaypointsInOrder) {
  PlannerParameters p;
  PlannerGoal goal;
  goal.waypoints = {{1, 0, 0}, {1, 1, 0}};
  NominalPlanner planner(goal, p);
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  Twist t = planner.plan(tool);
  EXPECT_NEAR(t.head<3>().norm(), p.max_speed, 1e-12);
  EXPECT_GT(t[0], 0.99 * p.max_speed);
  tool.translation() = Eigen::Vector3d(1, 0.001, 0);  // within tolerance of the first waypoint
  t = planner.plan(tool);
  EXPECT_GT(t[1], 0.99 * p.max_speed);
  EXPECT_EQ(planner.currentWaypoint(), Eigen::Vector3d(1, 1, 0));
  // Near the last waypoint the P-gain takes over from the cap.
  tool.translation() = Eigen::Vector3d(1, 0.98, 0);
  t = planner.plan(tool);
  EXPECT_NEAR(t[1], p.gain * 0.02, 1e-12);
}

TEST(Simulator, VelocityLimitScalesUniformly) {
  const config::ArmModel arm = test::makeTestArm("a", {0, 0, 0});
  Eigen::VectorXd qdot(7);
  qdot << 4, -1, 0, 0, 0, 0, 1;  // 2× the 2 rad/s limit on joint 1
  limitJointVelocity(arm.chain, qdot);
  EXPECT_NEAR(qdot[0], 2.0, 1e-12);
  EXPECT_NEAR(qdot[1], -0.5, 1e-12);
  EXPECT_NEAR(qdot[6], 0.5, 1e-12);
}

TEST(Controllers, NominalTracksAReachableTwist) {
  const config::ArmModel arm = test::makeTestArm("a", {0, 0, 0});
  Eigen::VectorXd q(7);
  q << 0.2, 0.5, 0.1, 0.9, 0.0, 0.6, 0.0;
  std::array<ArmTickState, 2> arms;
  for (auto& s : arms) {
    s.q = q;
    s.pose.resize(7);
    arm.chain.forward(q, s.pose);
    s.tip_jacobian.resize(6, 7);
    arm.chain.tipJacobian(s.pose, s.tip_jacobian);
    s.planned << 0.1, -0.05, 0.02, 0, 0, 0.1;
  }
  NominalController none(1e-4);
  ControllerOutput out;
  out.qdot = {Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7)};
  none.step(arms, out);
  EXPECT_LT((arms[0].tip_jacobian * out.qdot[0] - arms[0].planned).norm(), 1e-5);
}

// With no plan, the potential field alone must push the closest spheres apart.
TEST(Controllers, PotentialFieldOpensTheGap) {
  const config::ControlModel model = test::makeTestModel(0.4);
  std::array<ArmTickState, 2> arms;
  for (int a = 0; a < 2; ++a) {
    // Joint 1 turns the y-axis joints so that joints 2 and 4 lean each arm toward the other.
    arms[a].q.setZero(7);
    arms[a].q << (a == 0 ? -M_PI / 2 : M_PI / 2), 0.1, 0, 0.1, 0, 0, 0;
    arms[a].pose.resize(7);
    model.arms[a].chain.forward(arms[a].q, arms[a].pose);
    arms[a].tip_jacobian.resize(6, 7);
    model.arms[a].chain.tipJacobian(arms[a].pose, arms[a].tip_jacobian);
    arms[a].planned.setZero();
  }
  const SphereGapEvaluator spheres(model);
  const double before = spheres.evaluate(arms[0].pose, arms[1].pose).gap;
  ASSERT_LT(before, 0.1) << "the fixture should put the arms within the influence distance";
  ASSERT_GT(before, 0.0);
  PotentialFieldController apf(model, ApfParameters{});
  ControllerOutput out;
  out.qdot = {Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7)};
  apf.step(arms, out);
  EXPECT_EQ(out.status, runtime::Status::Repulsing);
  std::array<kin::ChainPose, 2> after{kin::ChainPose(7), kin::ChainPose(7)};
  for (int a = 0; a < 2; ++a) {
    const Eigen::VectorXd q_next = arms[a].q + 1e-3 * out.qdot[a];
    model.arms[a].chain.forward(q_next, after[a]);
  }
  EXPECT_GT(spheres.evaluate(after[0], after[1]).gap, before);
}

TEST(Scenario, DerivedTargetsAndDeterministicRandomBatch) {
  const config::ControlModel model = test::makeTestModel(0.6);
  SimulationConfig config;
  config.home["left"] = {0.0, 0.6, 0.0, 0.8, 0.0, 0.5, 0.0};
  config.home["right"] = {0.0, 0.6, 0.0, 0.8, 0.0, 0.5, 0.0};
  config.crossing_depth = 0.15;
  const ScenarioSet set(model, config);
  const Eigen::Vector3d e0 = set.homeTool()[0].translation(), e1 = set.homeTool()[1].translation();
  const Scenario same = set.sameTarget();
  EXPECT_TRUE(same.goals[0].waypoints.back().isApprox(0.5 * (e0 + e1)));
  EXPECT_TRUE(same.goals[1].waypoints.back().isApprox(0.5 * (e0 + e1)));
  const Scenario c1 = set.crossing(1);
  // Each crossing target lies past the middle, on the other arm's side.
  const Eigen::Vector3d across = (e1 - e0).normalized();
  EXPECT_GT((c1.goals[0].waypoints.back() - 0.5 * (e0 + e1)).dot(across), 0.03);
  EXPECT_LT((c1.goals[1].waypoints.back() - 0.5 * (e0 + e1)).dot(across), -0.03);
  EXPECT_TRUE(set.reachable(0, c1.goals[0].waypoints.back()));
  EXPECT_GT(c1.goals[0].waypoints.back().z(), c1.goals[1].waypoints.back().z());
  EXPECT_LT(set.crossing(2).goals[0].waypoints.back().z(), set.crossing(2).goals[1].waypoints.back().z());
  EXPECT_THROW(set.crossing(4), Error);
  EXPECT_EQ(set.standardSet().size(), 4u);

  const auto batch = set.randomBatch(5, 6);
  const auto again = set.randomBatch(5, 6);
  const SphereGapEvaluator spheres(model);
  for (size_t i = 0; i < batch.size(); ++i) {
    EXPECT_TRUE(batch[i].goals[0].waypoints.back().isApprox(again[i].goals[0].waypoints.back()));
    const double conflict = std::sqrt(runtime::segmentSegmentDistance2(e0, batch[i].goals[0].waypoints.back(), e1,
                                                                       batch[i].goals[1].waypoints.back()));
    EXPECT_LE(conflict, config.random.conflict_distance);
  }
  EXPECT_FALSE(batch[0].goals[0].waypoints.back().isApprox(batch[1].goals[0].waypoints.back()));
  EXPECT_FALSE(batch[0].goals[0].waypoints.back().isApprox(set.randomBatch(6, 1)[0].goals[0].waypoints.back()));
  EXPECT_EQ(set.parse("random:5").goals[1].waypoints.back(), batch[0].goals[1].waypoints.back());
  // A batch run replayed by the name validate and tune print for it.
  EXPECT_EQ(batch[4].name, "random:5#4");
  const Scenario replayed = set.parse(batch[4].name);
  EXPECT_EQ(replayed.name, batch[4].name);
  EXPECT_EQ(replayed.goals[0].waypoints.back(), batch[4].goals[0].waypoints.back());
  EXPECT_EQ(replayed.goals[1].waypoints.back(), batch[4].goals[1].waypoints.back());
  for (const char* bad : {"random:5#", "random:#4", "random:5#-1", "random:5#x", "random:5#4#1"})
    EXPECT_THROW(set.parse(bad), Error) << bad;
  EXPECT_EQ(set.parse("crossing:2").name, "crossing:2");
  EXPECT_THROW(set.parse("crossing:x"), Error);
  EXPECT_THROW(set.parse("sideways"), Error);
}

TEST(SimulationConfig, ParsesEveryKeyAndRejectsUnknownOnes) {
  const SimulationConfig c = parseSimulationConfig(
      "duration: 12\nplanner: {gain: 2, max_speed: 0.1, tolerance: 0.005}\n"
      "home: {left: [1, 2], right: [3, 4]}\nsame_target: [0.5, 0, 0.3]\n"
      "crossing: [{left: [1, 2, 3], right: [4, 5, 6]}]\ncrossing_offset: 0.2\n"
      "random: {conflict_distance: 0.05, spread: 0.3, clearance: 0.01}\n",
      "demo.yaml");
  EXPECT_EQ(c.duration, 12);
  EXPECT_EQ(c.planner.gain, 2);
  EXPECT_EQ(c.planner.max_speed, 0.1);
  EXPECT_EQ(c.planner.tolerance, 0.005);
  EXPECT_EQ(c.home.at("right"), (std::vector<double>{3, 4}));
  EXPECT_EQ(*c.same_target, Eigen::Vector3d(0.5, 0, 0.3));
  ASSERT_EQ(c.crossing.size(), 1u);
  EXPECT_EQ(c.crossing[0].right, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(c.crossing_offset, 0.2);
  EXPECT_EQ(c.random.spread, 0.3);
  EXPECT_EQ(parseSimulationConfig("", "x.yaml").duration, SimulationConfig{}.duration);
  try {
    parseSimulationConfig("planner: {speed: 1}\n", "demo.yaml");
    FAIL() << "unknown key accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::RobotConfig);
    EXPECT_STREQ(e.what(), "demo.yaml: simulation.planner.speed: unknown key");
  }
  EXPECT_THROW(parseSimulationConfig("duration: -1\n", "d.yaml"), Error);
  EXPECT_THROW(parseSimulationConfig("same_target: [1, 2]\n", "d.yaml"), Error);
}

// A hand-made trace with known collisions, oscillations and a stall.
TEST(Metrics, CountsFromAHandMadeTrace) {
  Trace trace;
  trace.dt = 0.1;
  trace.scenario = "hand";
  trace.controller = "none";
  // Arm 0: approaches 1 m → 0.5 m (5 ticks), retreats to 0.7 (2 ticks), approaches to 0 (7 ticks).
  std::vector<double> errors = {1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.6, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.0};
  for (size_t t = 0; t < errors.size(); ++t) {
    TraceSample s;
    s.t = 0.1 * t;
    s.ee[0] = Eigen::Vector3d(errors[t], 0, 0);
    s.target_error[0] = errors[t];
    s.ee[1] = Eigen::Vector3d(0, 1, 0);  // arm 1 parked 0.5 m away from its target: stalls
    s.target_error[1] = 0.5;
    s.true_distance = (t == 3 || t == 4 || t == 9) ? 0.0 : 0.1 + 0.01 * t;
    s.sphere_gap = s.true_distance - 0.01;
    s.beta_min = 0.5 - 0.01 * t;
    trace.samples.push_back(s);
  }
  MetricsParameters p;
  p.stall_window = 0.5;
  const RunMetrics m = computeMetrics(trace, p);
  EXPECT_EQ(m.ticks, 15);
  EXPECT_EQ(m.collision_ticks, 3);
  EXPECT_EQ(m.collision_events, 2);
  EXPECT_EQ(m.min_distance, 0.0);
  EXPECT_NEAR(m.min_beta, 0.36, 1e-12);
  EXPECT_TRUE(m.arms[0].reached);
  EXPECT_NEAR(m.arms[0].time_to_target, 1.4, 1e-12);
  EXPECT_NEAR(m.arms[0].path_length, 0.5 + 0.2 + 0.7, 1e-12);
  EXPECT_EQ(m.arms[0].oscillations, 2);  // approach → retreat → approach
  EXPECT_EQ(m.arms[0].stalls, 0);
  EXPECT_FALSE(m.arms[1].reached);
  EXPECT_EQ(m.arms[1].stalls, 1);
  EXPECT_FALSE(m.success);
  EXPECT_TRUE(std::isnan(m.time_to_target));
  // Jerk of arm 1 (parked) is zero; arm 0 has velocity reversals.
  EXPECT_EQ(m.arms[1].rms_jerk, 0.0);
  EXPECT_GT(m.arms[0].rms_jerk, 0.0);
}

// Commanded joint accelerations and the smoothness summary, hand-computed.
TEST(Metrics, AccelerationAgainstItsLimitAndSmoothnessPercentiles) {
  Trace trace;
  trace.dt = 0.02;
  trace.max_acceleration[0] = Eigen::Vector2d(8.0, 8.0);
  // Arm 0, joint 0: 0 → 0.1 → 0.3 → 0.3 rad/s, then the recorded end (qdot 0, not commanded):
  // accelerations 5, 10, 0 rad/s², i.e. 0.625, 1.25, 0 of the limit; one tick above it.
  const std::vector<double> joint0 = {0.1, 0.3, 0.3, 0.0};
  for (size_t t = 0; t < joint0.size(); ++t) {
    TraceSample s;
    s.t = 0.02 * t;
    s.qdot[0] = Eigen::Vector2d(joint0[t], 0.0);
    s.qdot[1] = Eigen::VectorXd::Zero(1);
    trace.samples.push_back(s);
  }
  const RunMetrics m = computeMetrics(trace);
  EXPECT_NEAR(m.arms[0].max_acceleration, 10.0, 1e-9);
  EXPECT_NEAR(m.arms[0].max_acceleration_ratio, 1.25, 1e-9);
  EXPECT_EQ(m.arms[0].acceleration_violations, 1);
  EXPECT_TRUE(std::isnan(m.arms[1].max_acceleration_ratio));  // no limits given

  // Nearest-rank percentiles: of 1..20, the median is the 10th value, p95 the 19th.
  std::vector<double> values;
  for (int v = 20; v >= 1; --v) values.push_back(v);
  EXPECT_EQ(percentile(values, 0.5), 10.0);
  EXPECT_EQ(percentile(values, 0.95), 19.0);
  EXPECT_EQ(percentile({}, 0.5), 0.0);
  // The summary takes each run's worse arm.
  std::vector<RunMetrics> runs(3);
  runs[0].arms[0].oscillations = 3, runs[0].arms[1].oscillations = 12;
  runs[1].arms[0].oscillations = 1;
  runs[2].arms[1].oscillations = 4;
  runs[0].arms[1].rms_jerk = 30, runs[1].arms[0].rms_jerk = 10, runs[2].arms[0].rms_jerk = 20;
  runs[1].arms[0].max_acceleration_ratio = 0.9;
  runs[2].arms[1].max_acceleration_ratio = 1.1, runs[2].arms[1].acceleration_violations = 2;
  const ControllerSummary summary = summarize("guarded", {&runs[0], &runs[1], &runs[2]});
  EXPECT_EQ(summary.reversals_median, 4.0);  // of 12, 1, 4
  EXPECT_EQ(summary.reversals_max, 12);
  EXPECT_EQ(summary.jerk_median, 20.0);
  EXPECT_EQ(summary.jerk_p95, 30.0);
  EXPECT_NEAR(summary.max_acceleration_ratio, 1.1, 1e-15);
  EXPECT_EQ(summary.acceleration_violations, 2);
}

}  // namespace
}  // namespace sg::sim

namespace sg::sim {
namespace {

// The home pose of the test arms is q = 0 (the middle of ±2.9): both arms straight up, their
// spheres (r 5 cm, margin 2.5 cm) level with each other at z 0.15, 0.275, ..., so the closest
// pair's gap is the separation minus two radii and β = gap / (2 · 2.5 cm).
TEST(HomeCheck, NamesThePairThatRepelsAtHomeWithItsBetaAndGap) {
  SimulationConfig upright;  // given, so that no home search moves the arms off q = 0
  upright.home = {{"left", std::vector<double>(7, 0.0)}, {"right", std::vector<double>(7, 0.0)}};
  const config::ControlModel apart = test::makeTestModel(0.6);  // gap 0.5 m: β 10
  EXPECT_FALSE(repulsionAtHome(apart, ScenarioSet(apart, upright)).has_value());

  const config::ControlModel close = test::makeTestModel(0.14);  // gap 4 cm: β 0.8
  const auto arms = repulsionAtHome(close, ScenarioSet(close, upright));
  ASSERT_TRUE(arms.has_value());
  EXPECT_NEAR(arms->beta, 0.8, 1e-9);
  EXPECT_NEAR(arms->gap, 0.04, 1e-9);
  EXPECT_EQ(arms->sphere_a.rfind("left sphere ", 0), 0u) << arms->sphere_a;
  EXPECT_EQ(arms->sphere_b.rfind("right sphere ", 0), 0u) << arms->sphere_b;

  // A body sphere 14 cm in front of the left arm's fourth sphere (frame 4 at z 0.5, center
  // 7.5 cm above): gap 4 cm, β 0.8; every other sphere is farther (the third: 20.5 cm).
  config::ControlModel with_body = test::makeTestModel(0.6);
  with_body.body_links.push_back({"torso", Eigen::Isometry3d::Identity()});
  with_body.body.push_back({{Eigen::Vector3d(0.14, 0.3, 0.575), 0.05}, "torso", 0.025});
  const auto body = repulsionAtHome(with_body, ScenarioSet(with_body, upright));
  ASSERT_TRUE(body.has_value());
  EXPECT_NEAR(body->beta, 0.8, 1e-9);
  EXPECT_NEAR(body->gap, 0.04, 1e-9);
  EXPECT_EQ(body->sphere_a, "left sphere 3 (link left_link4)");
  EXPECT_EQ(body->sphere_b, "body sphere 0 (link torso)");
  const std::string warning = homeRepulsionWarning(*body);
  EXPECT_NE(warning.find("left sphere 3 (link left_link4) and body sphere 0 (link torso)"), std::string::npos) << warning;
  EXPECT_NE(warning.find("beta 0.8, sphere gap 40.0 mm"), std::string::npos) << warning;
  EXPECT_EQ(warning.find('\n'), std::string::npos);
  EXPECT_NE(warning.find("inside their influence"), std::string::npos) << warning;

  // Overlap (the body sphere 8 cm from the center: gap −2 cm, β −0.4) is a predicted collision.
  with_body.body[0].center.x() = 0.08;
  const auto overlap = repulsionAtHome(with_body, ScenarioSet(with_body, upright));
  ASSERT_TRUE(overlap.has_value());
  EXPECT_NEAR(overlap->beta, -0.4, 1e-9);
  EXPECT_NEAR(overlap->gap, -0.02, 1e-9);
  EXPECT_NE(homeRepulsionWarning(*overlap).find(" overlap (beta -0.4, sphere gap -20.0 mm)"), std::string::npos)
      << homeRepulsionWarning(*overlap);
}

}  // namespace
}  // namespace sg::sim

namespace sg::sim {
namespace {

// The test arms with a box on every link (or only on the first), 0.3 m apart, bent at home.
struct SequentialBench {
  config::ControlModel model = test::makeTestModel(0.3);
  SimulationConfig config;
  std::unique_ptr<MeshGroundTruth> truth;
  explicit SequentialBench(int boxed_links) {
    config.home["left"] = {0.0, 0.6, 0.0, 0.8, 0.0, 0.5, 0.0};
    config.home["right"] = {0.0, 0.6, 0.0, 0.8, 0.0, 0.5, 0.0};
    std::vector<ArmBody> bodies;
    for (int a = 0; a < 2; ++a)
      for (int k = 1; k <= boxed_links; ++k)
        bodies.push_back({a, k, model.arms[a].chain.joints()[k - 1].link, test::boxMesh({0.03, 0.04, 0.07}, {0, 0, 0.07})});
    truth = std::make_unique<MeshGroundTruth>(bodies);
  }
  SequentialOrder order(const Eigen::Vector3d& left_target, const Eigen::Vector3d& right_target) const {
    const ScenarioSet set(model, config);
    const Simulator simulator(model, truth.get());
    SimulationOptions options;
    options.duration = 15;
    Scenario scenario;
    scenario.name = "test";
    scenario.home = set.home();
    scenario.goals[0].waypoints = {left_target};
    scenario.goals[1].waypoints = {right_target};
    return sequentialOrder(simulator, model, scenario, options);
  }
};

// Swapping hands: each target is where the other hand waits at home, so whichever arm goes
// first runs into the other's hand, in both orders. With boxes on the first links only (the
// hands pass through each other untouched) the same targets are solved left first: the
// targets are reachable and it is the contact that decides.
TEST(SequentialCheck, SwappedHandsHaveNoOrderUnlessTheHandsCannotTouch) {
  const SequentialBench all_links(7), base_links(1);
  const ScenarioSet set(all_links.model, all_links.config);
  const Eigen::Vector3d left_home = set.homeTool()[0].translation(), right_home = set.homeTool()[1].translation();
  EXPECT_EQ(all_links.order(right_home, left_home), SequentialOrder::Neither);
  EXPECT_EQ(base_links.order(right_home, left_home), SequentialOrder::LeftFirst);
}

// One arm's target is where the other hand waits at home, the other arm's target is out of
// the way: only the order that first clears the way works.
TEST(SequentialCheck, TheArmThatClearsTheWayGoesFirst) {
  const SequentialBench bench(7);
  const ScenarioSet set(bench.model, bench.config);
  const Eigen::Vector3d left_home = set.homeTool()[0].translation(), right_home = set.homeTool()[1].translation();
  // Away from the other arm: left stands at +y, right at −y.
  const Eigen::Vector3d left_outward(0, 0.25, -0.1), right_outward(0, -0.25, -0.1);
  EXPECT_EQ(bench.order(left_home + left_outward, left_home), SequentialOrder::LeftFirst);
  EXPECT_EQ(bench.order(right_home, right_home + right_outward), SequentialOrder::RightFirst);
  EXPECT_STREQ(sequentialOrderName(SequentialOrder::RightFirst), "right_first");
}

}  // namespace
}  // namespace sg::sim

namespace sg::sim {
namespace {

// Without simulation.home the test arms' middle of range is q = 0: both arms straight up, a
// singular pose. The search must leave it for a pose that is regular, repels nowhere, has
// both tools ahead (+x) of their shoulders and nearer each other than the shoulders, and it
// must find the same pose every time.
TEST(HomeSearch, LeavesASingularMiddleForAClearPoseInFrontTheSameEveryTime) {
  const config::ControlModel model = test::makeTestModel(0.6);
  const HomeSearch first = searchHomePose(model, {std::nullopt, std::nullopt});
  const HomeSearch again = searchHomePose(model, {std::nullopt, std::nullopt});
  EXPECT_GT(first.draws, 0) << first.note;
  EXPECT_TRUE(first.in_front) << first.note;
  EXPECT_GE(first.beta_min, 1.0) << first.note;
  for (int a = 0; a < 2; ++a) EXPECT_EQ(first.home[a], again.home[a]);
  std::array<kin::ChainPose, 2> pose;
  for (int a = 0; a < 2; ++a) {
    const kin::Chain& chain = model.arms[static_cast<size_t>(a)].chain;
    pose[a].resize(chain.dof());
    chain.forward(first.home[a], pose[a]);
    EXPECT_GT(pose[a].tip.translation().x(), pose[a].origins.col(0).x()) << "arm " << a;
    for (int k = 0; k < chain.dof(); ++k) {
      EXPECT_GE(first.home[a][k], chain.joints()[static_cast<size_t>(k)].lower);
      EXPECT_LE(first.home[a][k], chain.joints()[static_cast<size_t>(k)].upper);
    }
  }
  EXPECT_LE((pose[0].tip.translation() - pose[1].tip.translation()).norm(),
            (pose[0].origins.col(0) - pose[1].origins.col(0)).norm());
  // The scenario set uses it, and a configured arm keeps its own home.
  const ScenarioSet set(model, SimulationConfig{});
  EXPECT_EQ(set.home()[0], first.home[0]);
  SimulationConfig left_given;
  left_given.home = {{"left", std::vector<double>(7, 0.1)}};
  const HomeSearch right_only = searchHomePose(model, {Eigen::VectorXd::Constant(7, 0.1), std::nullopt});
  EXPECT_EQ(right_only.home[0], Eigen::VectorXd::Constant(7, 0.1));
  EXPECT_EQ(ScenarioSet(model, left_given).home()[0], Eigen::VectorXd::Constant(7, 0.1));
}

}  // namespace
}  // namespace sg::sim
