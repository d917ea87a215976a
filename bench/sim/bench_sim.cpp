// Cost of the simulation: the ground-truth mesh distance, one simulated tick (planner,
// controller, FCL), one whole run, and the validate batch on two threads.
//
// Models are the coarse mesh-slice spheres (4 per link) unless SPHEREGUARD_BENCH_SPHERES
// names a control-point YAML for the demo robot (e.g. one exported by `sphereguard export`).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

#include "sphereguard/config/control_yaml.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/sim/coarse_sphere_model.h"
#include "sphereguard/sim/scenario.h"
#include "sphereguard/sim/simulator.h"
#include "sphereguard/sim/validation.h"

namespace {

using namespace sg;

struct BenchRobot {
  robot::RobotModel robot;
  robot::RobotConfig config;
  config::ControlModel model;
  std::unique_ptr<sim::MeshGroundTruth> truth;
  std::unique_ptr<sim::ScenarioSet> scenarios;
};

std::unique_ptr<BenchRobot> loadRobot(const std::filesystem::path& urdf, const std::filesystem::path& config,
                                      const char* spheres_env) {
  auto r = std::make_unique<BenchRobot>();
  r->robot = robot::RobotModel::load(urdf);
  r->config = robot::loadRobotConfig(config);
  const char* spheres = spheres_env ? std::getenv(spheres_env) : nullptr;
  if (spheres != nullptr && *spheres != '\0')
    r->model = config::readControlYaml(spheres);
  else
    r->model = sim::coarseSphereModel(r->robot, r->config.arms, r->config.geometry, 4, r->config.repulsion_threshold);
  r->truth = std::make_unique<sim::MeshGroundTruth>(r->robot, r->model, r->config.geometry);
  r->scenarios = std::make_unique<sim::ScenarioSet>(
      r->model, sim::parseSimulationConfig(r->config.simulation_yaml, config.string()));
  return r;
}

BenchRobot* demo() {
  static auto robot = loadRobot(std::filesystem::path(SPHEREGUARD_SOURCE_DIR) / "meshes/demo_dual_arm/demo_dual_arm.urdf",
                                std::filesystem::path(SPHEREGUARD_SOURCE_DIR) / "configs/demo.yaml",
                                "SPHEREGUARD_BENCH_SPHERES");
  return robot.get();
}

BenchRobot* baxter() {
  static std::unique_ptr<BenchRobot> robot = [] {
    const char* dir = std::getenv("SPHEREGUARD_ROBOTS");
    if (dir == nullptr) return std::unique_ptr<BenchRobot>();
    const std::filesystem::path urdf = std::filesystem::path(dir) / "baxter/baxter_description/urdf/baxter.urdf";
    if (!std::filesystem::exists(urdf)) return std::unique_ptr<BenchRobot>();
    return loadRobot(urdf, std::filesystem::path(SPHEREGUARD_SOURCE_DIR) / "configs/baxter.yaml", nullptr);
  }();
  return robot.get();
}

BenchRobot* pick(int which) { return which == 0 ? demo() : baxter(); }

// The ground truth alone, at the poses of a guarded crossing run (near and far).
void BM_GroundTruthDistance(benchmark::State& state) {
  BenchRobot* r = pick(static_cast<int>(state.range(0)));
  if (r == nullptr) {
    state.SkipWithError("SPHEREGUARD_ROBOTS not set");
    return;
  }
  const sim::Simulator simulator(r->model, nullptr);
  auto guarded = sim::makeController(sim::ControllerKind::Guarded, r->model);
  sim::SimulationOptions options;
  options.settle_time = 0;
  options.duration = 6;
  const sim::Trace trace = simulator.run(r->scenarios->crossing(3), *guarded, options).trace;
  std::vector<std::array<kin::ChainPose, 2>> poses;
  for (const auto& s : trace.samples) {
    std::array<kin::ChainPose, 2> p;
    for (int a = 0; a < 2; ++a) {
      p[a].resize(r->model.arms[a].chain.dof());
      r->model.arms[a].chain.forward(s.q[a], p[a]);
    }
    poses.push_back(p);
  }
  size_t i = 0;
  for (auto _ : state) {
    const auto& p = poses[i++ % poses.size()];
    benchmark::DoNotOptimize(r->truth->minimumDistance(p[0], p[1]));
  }
  state.SetLabel(std::string(r->robot.name()) + ", " + std::to_string(r->truth->pairCount()) + " mesh pairs");
}
BENCHMARK(BM_GroundTruthDistance)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// One whole guarded run with ground truth; the per-tick time is the counter. Second
// argument: 1 = the exact mesh distance at every tick (sim, report traces), 0 = only at the
// ticks that decide the metrics (validate and tune batches); side by side in one run.
void BM_SimulatedRun(benchmark::State& state) {
  BenchRobot* r = pick(static_cast<int>(state.range(0)));
  if (r == nullptr) {
    state.SkipWithError("SPHEREGUARD_ROBOTS not set");
    return;
  }
  const sim::Simulator simulator(r->model, r->truth.get());
  const sim::Scenario scenario = r->scenarios->crossing(3);
  sim::SimulationOptions options;
  options.settle_time = 0;
  options.duration = 10;
  options.trace_every_distance = state.range(1) != 0;
  int64_t ticks = 0;
  for (auto _ : state) {
    auto guarded = sim::makeController(sim::ControllerKind::Guarded, r->model);
    ticks += simulator.run(scenario, *guarded, options).metrics.ticks;
  }
  // kIsRate|kInvert: seconds per tick, reported in microseconds by scaling the count.
  state.counters["tick_us"] = benchmark::Counter(static_cast<double>(ticks) * 1e-6,
                                                 benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(r->robot.name()) + ", guarded crossing:3, 10 s at 50 Hz, mesh distance " +
                 (options.trace_every_distance ? "every tick" : "for the metrics"));
}
BENCHMARK(BM_SimulatedRun)
    ->Args({0, 1})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// validate on two threads: the standard set plus a random batch (second argument) for all
// four controllers. The demo runs the default 200-run batch itself; Baxter a smaller one,
// and `batch200_s` extrapolates linearly to 200 (`sphereguard validate` prints the wall time
// of a real 200-run batch too).
void BM_ValidateBatch(benchmark::State& state) {
  BenchRobot* r = pick(static_cast<int>(state.range(0)));
  if (r == nullptr) {
    state.SkipWithError("SPHEREGUARD_ROBOTS not set");
    return;
  }
  const int kBatch = static_cast<int>(state.range(1));
  std::vector<sim::Scenario> scenarios = r->scenarios->standardSet();
  const size_t standard = scenarios.size();
  for (auto& s : r->scenarios->randomBatch(1, kBatch)) scenarios.push_back(std::move(s));
  sim::ValidationOptions options;
  options.threads = 2;
  double seconds = 0;
  for (auto _ : state) {
    const auto result = sim::runValidation(r->model, r->truth.get(), scenarios, options);
    seconds += result.wall_seconds;
    benchmark::DoNotOptimize(result.summaries.size());
  }
  const double per_batch = seconds / static_cast<double>(state.iterations());
  state.counters["runs"] = static_cast<double>(scenarios.size() * options.controllers.size());
  state.counters["batch200_s_extrapolated"] =
      per_batch * static_cast<double>(standard + 200) / static_cast<double>(standard + kBatch);
  state.SetLabel(std::string(r->robot.name()) + ", " + std::to_string(standard) + "+" + std::to_string(kBatch) +
                 " scenarios x 4 controllers, 2 threads");
}
BENCHMARK(BM_ValidateBatch)->Args({0, 200})->Args({1, 24})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
