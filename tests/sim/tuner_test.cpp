// The tuner: its score against hand-computed values, how parameters land in the model,
// the search on the demo robot (never worse than the start, constraint respected,
// deterministic), its config section, and that a tuned YAML loads in the runtime unchanged.
#include <gtest/gtest.h>

#include <cmath>

#include "sphereguard/common/error.h"
#include "sphereguard/config/control_document.h"
#include "sphereguard/config/control_yaml.h"
#include "sphereguard/runtime/controller_model.h"
#include "sphereguard/sim/scenario.h"
#include "sim/sim_fixtures.h"
#include "sphereguard/sim/sim_setup.h"
#include "sphereguard/sim/tuner.h"
#include "sphereguard/sim/tuning_config.h"
#include "support/test_support.h"

namespace sg::sim {
namespace {

RunMetrics run(bool reached0, double time0, double error0, bool reached1, double time1, double error1,
               double min_distance, int collision_ticks = 0) {
  RunMetrics r;
  r.arms[0].reached = reached0;
  r.arms[0].time_to_target = reached0 ? time0 : std::nan("");
  r.arms[0].final_error = error0;
  r.arms[1].reached = reached1;
  r.arms[1].time_to_target = reached1 ? time1 : std::nan("");
  r.arms[1].final_error = error1;
  r.min_distance = min_distance;
  r.collision_ticks = collision_ticks;
  return r;
}

TEST(TunerScore, MatchesHandComputedValues) {
  // Run 1: both reached (2 s, 4 s). Run 2: one reached at 6 s, the other stopped 0.1 m short.
  // Duration 20 s, planner speed cap 0.2 m/s: the unreached arm costs 20 + 0.1/0.2 = 20.5 s.
  const std::vector<RunMetrics> runs{run(true, 2, 0.005, true, 4, 0.004, 0.030),
                                     run(true, 6, 0.003, false, 0, 0.1, 0.012)};
  const BatchScore s = scoreBatch(runs, 0.01, 20.0, 0.2);
  EXPECT_EQ(s.runs, 2);
  EXPECT_EQ(s.arms_total, 4);
  EXPECT_EQ(s.arms_reached, 3);
  EXPECT_NEAR(s.mean_time_to_target, (2.0 + 4.0 + 6.0) / 3, 1e-12);
  EXPECT_NEAR(s.cost, (2.0 + 4.0 + 6.0 + 20.5) / 4, 1e-12);
  EXPECT_NEAR(s.min_distance, 0.012, 1e-15);
  EXPECT_TRUE(s.feasible);
  // 12 mm is short of a 15 mm clearance; a touching run is never feasible.
  EXPECT_FALSE(scoreBatch(runs, 0.015, 20.0, 0.2).feasible);
  const BatchScore touching = scoreBatch({run(true, 1, 0, true, 1, 0, 0.0, 3)}, 0.0, 20.0, 0.2);
  EXPECT_EQ(touching.collisions, 1);
  EXPECT_FALSE(touching.feasible);
}

TEST(TunerParameters, MarginGroupsPairTheArmsLinkByLink) {
  const config::ControlModel model = test::makeTestModel(0.6);
  const auto groups = marginGroups(model);
  ASSERT_EQ(groups.size(), 7u);
  EXPECT_EQ(groups[2].links, (std::vector<std::string>{"left_link3", "right_link3"}));
  EXPECT_NE(groups[2].name.find("left_link3"), std::string::npos);
}

TEST(TunerParameters, MarginsFollowRhoAndTheirGroupScale) {
  config::ControlModel base = test::makeTestModel(0.6);
  base.controller.rho = 0.05;
  config::BodySphere body;
  body.link = "torso";
  body.radius = 0.1;
  body.margin = 0.03;
  base.body.push_back(body);
  const auto groups = marginGroups(base);
  TuningParameters p = currentParameters(base, groups.size());
  p.rho = 0.10;  // twice the base: every margin doubles ...
  p.alpha = 9;
  p.v_max = 0.4;
  p.margin_scale[2] = 1.5;  // ... and link 3's by another 1.5
  const config::ControlModel tuned = applyParameters(base, groups, p);
  EXPECT_DOUBLE_EQ(tuned.controller.rho, 0.10);
  EXPECT_DOUBLE_EQ(tuned.controller.alpha, 9);
  EXPECT_DOUBLE_EQ(tuned.controller.v_max, 0.4);
  for (const auto& arm : tuned.arms)
    for (const auto& s : arm.spheres)
      EXPECT_NEAR(s.margin, s.link.ends_with("link3") ? 0.025 * 2 * 1.5 : 0.025 * 2, 1e-15) << s.link;
  EXPECT_NEAR(tuned.body[0].margin, 0.06, 1e-15);
  EXPECT_DOUBLE_EQ(tuned.arms[0].spheres[0].radius, base.arms[0].spheres[0].radius);  // radii untouched
  p.margin_scale.pop_back();
  EXPECT_THROW(applyParameters(base, groups, p), Error);
}

TEST(TuningConfig, ParsesBoundsAndRejectsBadValuesNamingTheKey) {
  const TuningConfig c = parseTuningConfig(
      "{rho: [0.01, 0.08], alpha: [3, 9], clearance: 0.02, batch: 12, evaluations: 20, screening: 6, algorithm: sbplx}",
      "x.yaml");
  EXPECT_DOUBLE_EQ(c.bounds.rho.lo, 0.01);
  EXPECT_DOUBLE_EQ(c.bounds.rho.hi, 0.08);
  EXPECT_DOUBLE_EQ(c.bounds.alpha.hi, 9);
  EXPECT_DOUBLE_EQ(c.clearance, 0.02);
  EXPECT_EQ(c.batch, 12);
  EXPECT_EQ(c.evaluations, 20);
  EXPECT_EQ(c.algorithm, TuningAlgorithm::Sbplx);
  EXPECT_EQ(c.screeningCount(), 6);
  // Default: a quarter of the budget; never all of it (the start is evaluation 1).
  EXPECT_EQ(parseTuningConfig("{evaluations: 60}", "x.yaml").screeningCount(), 15);
  EXPECT_EQ(parseTuningConfig("{evaluations: 4, screening: 9}", "x.yaml").screeningCount(), 3);
  const std::pair<const char*, const char*> bad[] = {
      {"{rho: [0.1, 0.05]}", "tuning.rho"},      {"{rho: 0.05}", "tuning.rho"},
      {"{alpha: [-1, 3]}", "tuning.alpha"},      {"{batch: 2.5}", "tuning.batch"},
      {"{algorithm: lbfgs}", "tuning.algorithm"}, {"{speed: 1}", "tuning.speed"},
      {"{clearance: -0.01}", "tuning.clearance"}, {"{screening: -1}", "tuning.screening"}};
  for (const auto& [text, key] : bad) {
    try {
      parseTuningConfig(text, "x.yaml");
      ADD_FAILURE() << text << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::RobotConfig) << text;
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("x.yaml"), std::string::npos) << e.what();
    }
  }
}

// The demo robot with its coarse mesh-slice spheres and real-mesh ground truth.
struct DemoSetup {
  SimSetup setup;
  std::vector<Scenario> training;
  TuningOptions options;
};

DemoSetup demoSetup(int batch, int evaluations) {
  SimSetupOptions o;
  o.urdf = test::demoUrdf();
  o.config = test::sourceDir() / "configs/demo.yaml";
  o.coarse_spheres = 3;
  DemoSetup d{loadSimSetup(o), {}, {}};
  const ScenarioSet set(d.setup.model, d.setup.simulation);
  d.training = set.randomBatch(7, batch);
  d.options.config.evaluations = evaluations;
  d.options.simulation.duration = 8;
  d.options.simulation.planner = d.setup.simulation.planner;
  return d;
}

TEST(Tuner, OnTheDemoNeverEndsWorseThanItsFeasibleStartAndIsDeterministic) {
  DemoSetup d = demoSetup(3, 8);
  int progress_calls = 0;
  d.options.progress = [&](const TuningEvaluation&) { ++progress_calls; };
  const TuningResult a = tune(d.setup.model, d.setup.truth.get(), d.training, d.options);
  ASSERT_FALSE(a.evaluations.empty());
  EXPECT_LE(static_cast<int>(a.evaluations.size()), 8);
  EXPECT_EQ(progress_calls, static_cast<int>(a.evaluations.size()));
  // Evaluation 1 is the model's own setting.
  EXPECT_DOUBLE_EQ(a.initial.rho, d.setup.model.controller.rho);
  EXPECT_DOUBLE_EQ(a.initial.alpha, d.setup.model.controller.alpha);
  ASSERT_TRUE(a.initial_score.feasible) << formatScore(a.initial_score);
  EXPECT_TRUE(a.best_score.feasible);
  EXPECT_LE(a.best_score.cost, a.initial_score.cost);
  for (const auto& e : a.evaluations) {
    if (e.score.feasible) {
      EXPECT_GE(e.score.cost, a.best_score.cost);
    }
    // The start, then the screening design (a quarter of the budget), then the local search.
    EXPECT_EQ(e.screening, e.index >= 2 && e.index <= 1 + a.screening) << "evaluation " << e.index;
  }
  EXPECT_EQ(a.screening, 2);
  // Re-evaluating the best setting reproduces its score (the batch is deterministic).
  const BatchScore again =
      evaluateBatch(applyParameters(d.setup.model, a.groups, a.best), d.setup.truth.get(), d.training, d.options);
  EXPECT_DOUBLE_EQ(again.cost, a.best_score.cost);
  d.options.threads = 1;
  d.options.progress = nullptr;
  const TuningResult b = tune(d.setup.model, d.setup.truth.get(), d.training, d.options);
  EXPECT_EQ(formatParameters(a.best), formatParameters(b.best));
  EXPECT_DOUBLE_EQ(a.best_score.cost, b.best_score.cost);
}

TEST(Tuner, LatinHypercubeFillsEveryStratumOnceAndFollowsItsSeed) {
  const int count = 7;
  const auto points = latinHypercube(4, count, 11);
  ASSERT_EQ(points.size(), static_cast<size_t>(count));
  for (size_t d = 0; d < 4; ++d) {
    std::vector<int> hits(count, 0);
    for (const auto& p : points) {
      ASSERT_EQ(p.size(), 4u);
      ASSERT_GE(p[d], 0.0);
      ASSERT_LT(p[d], 1.0);
      ++hits[static_cast<size_t>(p[d] * count)];
    }
    for (int h : hits) EXPECT_EQ(h, 1) << "coordinate " << d;
  }
  EXPECT_EQ(latinHypercube(4, count, 11), points);
  EXPECT_NE(latinHypercube(4, count, 12), points);
  EXPECT_TRUE(latinHypercube(3, 0, 1).empty());
}

TEST(Tuner, UnreachableClearanceLeavesNoFeasibleSettingAndKeepsTheLeastViolating) {
  DemoSetup d = demoSetup(2, 5);
  d.options.config.clearance = 2.0;  // 2 m between the arms: impossible
  const TuningResult r = tune(d.setup.model, d.setup.truth.get(), d.training, d.options);
  EXPECT_FALSE(r.best_score.feasible);
  for (const auto& e : r.evaluations) {
    EXPECT_FALSE(e.score.feasible);
    EXPECT_LE(e.score.min_distance, r.best_score.min_distance + 1e-12);  // least violating = largest clearance
  }
}

// End to end on Baxter (coarse mesh-slice spheres, conservative by construction): the tuned
// setting is feasible and no worse than the defaults on its batch, and on a held-out batch
// it never saw the arms keep the required clearance (the guard's, controller.guard_clearance).
TEST(Tuner, OnBaxterTheTunedSettingKeepsTheClearanceOnAHeldOutBatch) {
  SG_REQUIRE_ROBOT_FILE(urdf, "baxter/baxter_description/urdf/baxter.urdf");
  SimSetupOptions o;
  o.urdf = urdf;
  o.config = test::sourceDir() / "configs/baxter.yaml";
  o.coarse_spheres = 3;
  const SimSetup setup = loadSimSetup(o);
  ASSERT_DOUBLE_EQ(setup.model.controller.guard_clearance, 0.01);
  const ScenarioSet set(setup.model, setup.simulation);
  const std::vector<Scenario> training = set.randomBatch(3, 6);
  const std::vector<Scenario> holdout = set.randomBatch(1000006, 6);
  TuningOptions options;
  options.config = parseTuningConfig(setup.robot_config->tuning_yaml, "configs/baxter.yaml");
  options.config.clearance = 0.01;
  options.config.evaluations = 10;
  options.simulation.duration = 12;
  options.simulation.planner = setup.simulation.planner;
  options.seed = 3;
  const TuningResult r = tune(setup.model, setup.truth.get(), training, options);
  ASSERT_TRUE(r.best_score.feasible) << formatScore(r.best_score);
  EXPECT_LE(r.best_score.cost, r.initial_score.cost);
  EXPECT_EQ(r.screening, 2);
  const config::ControlModel tuned = applyParameters(setup.model, r.groups, r.best);
  const BatchScore defaults_holdout = evaluateBatch(setup.model, setup.truth.get(), holdout, options);
  const BatchScore tuned_holdout = evaluateBatch(tuned, setup.truth.get(), holdout, options);
  std::cout << "training  defaults: " << formatScore(r.initial_score) << "\n          tuned:    " << formatScore(r.best_score)
            << "\nheld-out  defaults: " << formatScore(defaults_holdout) << "\n          tuned:    "
            << formatScore(tuned_holdout) << "\n  " << formatParameters(r.best) << "\n";
  EXPECT_EQ(tuned_holdout.collisions, 0);
  EXPECT_GE(tuned_holdout.min_distance, options.config.clearance);
}

TEST(Tuner, TunedYamlLoadsInTheRuntimeUnchanged) {
  const config::ControlDocument base{test::makeTestModel(0.6)};
  const auto groups = marginGroups(base);
  TuningParameters p = currentParameters(base, groups.size());
  p.rho = 0.031;
  p.alpha = 7.25;
  p.v_max = 0.33;
  p.margin_scale[0] = 0.7;
  const config::ControlDocument tuned = applyParameters(base, groups, p);
  test::TempDir dir;
  const auto path = dir.path() / "tuned.yaml";
  config::writeControlYaml(path, tuned);
  const config::ControlModel read = config::readControlYaml(path);
  EXPECT_DOUBLE_EQ(read.controller.alpha, 7.25);
  EXPECT_DOUBLE_EQ(read.controller.v_max, 0.33);
  EXPECT_DOUBLE_EQ(read.controller.rho, 0.031);
  for (size_t a = 0; a < tuned.arms.size(); ++a)
    for (size_t i = 0; i < tuned.arms[a].spheres.size(); ++i)
      EXPECT_DOUBLE_EQ(read.arms[a].spheres[i].margin, tuned.arms[a].spheres[i].margin);
  const runtime::ControllerModel runtime_model = runtime::ControllerModel::fromYaml(path);
  EXPECT_DOUBLE_EQ(runtime_model.parameters().alpha, 7.25);
  EXPECT_DOUBLE_EQ(runtime_model.parameters().v_max, 0.33);
  ASSERT_EQ(runtime_model.arm(0).spheres.size(), tuned.arms[0].spheres.size());
  EXPECT_DOUBLE_EQ(runtime_model.arm(0).spheres[0].margin, tuned.arms[0].spheres[0].margin);
}

}  // namespace
}  // namespace sg::sim
