// Whole-robot fits on the real robots (env SPHEREGUARD_ROBOTS): the Panda at 8 spheres per
// link (collision OBJ) and Baxter at 10 spheres per arm (visual DAE), plus a comparison of
// NLopt's local optimizers on the Panda's links (counters: excess ratio per link).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <string>

#include "fit/robot_fitter.h"
#include "robot/robot_model.h"

namespace {

std::optional<std::filesystem::path> robotFile(const char* relative) {
  const char* dir = std::getenv("SPHEREGUARD_ROBOTS");
  if (dir == nullptr) return std::nullopt;
  std::filesystem::path p = std::filesystem::path(dir) / relative;
  if (!std::filesystem::exists(p)) return std::nullopt;
  return p;
}

// Every moving body with geometry, the arms as `inspect` proposes them.
sg::fit::RobotFitOptions optionsFor(const sg::robot::RobotModel& model, sg::robot::GeometryKind kind) {
  sg::fit::RobotFitOptions options;
  options.geometry = kind;
  // Development knobs: the optimizer's budget and sample counts.
  if (const char* e = std::getenv("SG_BENCH_EVALS")) options.link.evaluations_per_variable = std::atoi(e);
  if (const char* e = std::getenv("SG_BENCH_JOINT")) options.link.joint = static_cast<sg::fit::JointOptimizer>(std::atoi(e));
  if (const char* e = std::getenv("SG_BENCH_CENTER")) options.link.optimizer = static_cast<sg::fit::CenterOptimizer>(std::atoi(e));
  if (const char* e = std::getenv("SG_BENCH_SURFACE")) options.link.surface_samples = std::atoi(e);
  if (const char* e = std::getenv("SG_BENCH_VOLUME")) options.link.volume_points = std::atoi(e);
  std::set<std::string> in_arms;
  int index = 0;
  for (const auto& arm : model.proposeArms()) {
    sg::fit::ArmLinks links{"arm" + std::to_string(index++), sg::fit::armBodies(model, arm.base_link, arm.tip_link)};
    in_arms.insert(links.links.begin(), links.links.end());
    options.arms.push_back(links);
  }
  for (const auto& link : model.links()) {
    const std::string body = model.movingAncestor(link.name).first;
    if (!in_arms.count(body) && !model.rigidBodyMesh(body, kind).empty()) {
      options.body_links.push_back(body);
      in_arms.insert(body);
    }
  }
  return options;
}

void report(benchmark::State& state, const sg::fit::SphereSet& set) {
  state.counters["excess_ratio"] = set.total.excess_ratio;
  state.counters["coverage"] = set.total.surface_coverage;
  state.counters["certified_gap_bound_mm"] = set.total.certified_gap_bound * 1000;
  state.counters["spheres"] = set.total.n;
  for (const auto& link : set.links) state.counters["excess:" + link.link] = link.metrics.excess_ratio;
}

void BM_PandaPerLink8(benchmark::State& state) {
  auto urdf = robotFile("panda/franka_panda.urdf");
  if (!urdf) {
    state.SkipWithError("SPHEREGUARD_ROBOTS not set");
    return;
  }
  const auto model = sg::robot::RobotModel::load(*urdf);
  auto options = optionsFor(model, sg::robot::GeometryKind::Collision);
  options.budget = sg::fit::SphereBudget::PerLink;
  options.count = 8;
  options.method = state.range(0) == 0 ? sg::fit::FitMethod::Optimized : sg::fit::FitMethod::Cylinder;
  sg::fit::SphereSet set;
  for (auto _ : state) set = sg::fit::fitRobot(model, options);
  report(state, set);
}
BENCHMARK(BM_PandaPerLink8)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

void BM_PandaTotal88(benchmark::State& state) {
  auto urdf = robotFile("panda/franka_panda.urdf");
  if (!urdf) {
    state.SkipWithError("SPHEREGUARD_ROBOTS not set");
    return;
  }
  const auto model = sg::robot::RobotModel::load(*urdf);
  auto options = optionsFor(model, sg::robot::GeometryKind::Collision);
  options.budget = sg::fit::SphereBudget::Total;
  options.count = 88;
  sg::fit::SphereSet set;
  for (auto _ : state) set = sg::fit::fitRobot(model, options);
  report(state, set);
}
BENCHMARK(BM_PandaTotal88)->Unit(benchmark::kSecond)->Iterations(1);

void BM_BaxterVisualPerArm10(benchmark::State& state) {
  auto urdf = robotFile("baxter/baxter_description/urdf/baxter.urdf");
  if (!urdf) {
    state.SkipWithError("SPHEREGUARD_ROBOTS not set");
    return;
  }
  const auto model = sg::robot::RobotModel::load(*urdf);
  auto options = optionsFor(model, sg::robot::GeometryKind::Visual);
  options.budget = sg::fit::SphereBudget::PerArm;
  options.count = 10;
  options.method = state.range(0) == 0 ? sg::fit::FitMethod::Optimized : sg::fit::FitMethod::Cylinder;
  sg::fit::SphereSet set;
  for (auto _ : state) set = sg::fit::fitRobot(model, options);
  report(state, set);
}
BENCHMARK(BM_BaxterVisualPerArm10)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

void BM_DualUr10ePerArm10(benchmark::State& state) {
  auto urdf = robotFile("dual_ur10e/dual_ur10e.urdf");
  if (!urdf) {
    state.SkipWithError("SPHEREGUARD_ROBOTS not set");
    return;
  }
  const auto model = sg::robot::RobotModel::load(*urdf);
  auto options = optionsFor(model, sg::robot::GeometryKind::Collision);
  options.budget = sg::fit::SphereBudget::PerArm;
  options.count = 10;
  options.method = state.range(0) == 0 ? sg::fit::FitMethod::Optimized : sg::fit::FitMethod::Cylinder;
  sg::fit::SphereSet set;
  for (auto _ : state) set = sg::fit::fitRobot(model, options);
  report(state, set);
}
BENCHMARK(BM_DualUr10ePerArm10)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

// NLopt's local optimizers on the Panda at 8 spheres per link, same starts and budget.
void BM_PandaOptimizer(benchmark::State& state) {
  auto urdf = robotFile("panda/franka_panda.urdf");
  if (!urdf) {
    state.SkipWithError("SPHEREGUARD_ROBOTS not set");
    return;
  }
  const auto model = sg::robot::RobotModel::load(*urdf);
  auto options = optionsFor(model, sg::robot::GeometryKind::Collision);
  options.budget = sg::fit::SphereBudget::PerLink;
  options.count = 8;
  options.link.optimizer = static_cast<sg::fit::CenterOptimizer>(state.range(0));
  state.SetLabel(sg::fit::centerOptimizerName(options.link.optimizer));
  sg::fit::SphereSet set;
  for (auto _ : state) set = sg::fit::fitRobot(model, options);
  report(state, set);
}
BENCHMARK(BM_PandaOptimizer)->DenseRange(0, 4)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
