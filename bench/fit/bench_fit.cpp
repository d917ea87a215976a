// Whole-robot fits: the demo robot (in the tree) and the real robots of SPHEREGUARD_ROBOTS
// (skipped without it), optimized and with the paper's cylinder model at the same sphere
// counts; the Panda's frontier (spheres per link 4, 8, 16, 32) and its budget spread by need;
// NLopt's center searches compared on the Panda.
//
// Counters: excess_ratio, coverage, certified_gap_bound_mm, spheres (totals), protrusion_mm
// (the largest over the robot) and protrusion_off_base_mm (over every link but the root
// body), excess:LINK, n:LINK and protrusion_mm:LINK per link, cpu_seconds (all threads of
// the process during the fit) and load_average (the machine is shared: wall time alone says
// little about the fit).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <string>

#include "sphereguard/fit/robot_fitter.h"
#include "sphereguard/robot/robot_model.h"

namespace {

using sg::fit::FitMethod;
using sg::fit::SphereBudget;
using sg::robot::GeometryKind;

std::optional<std::filesystem::path> robotFile(const std::string& relative) {
  if (relative.rfind("demo:", 0) == 0)
    return std::filesystem::path(SPHEREGUARD_SOURCE_DIR) / relative.substr(5);
  const char* dir = std::getenv("SPHEREGUARD_ROBOTS");
  if (dir == nullptr) return std::nullopt;
  std::filesystem::path p = std::filesystem::path(dir) / relative;
  if (!std::filesystem::exists(p)) return std::nullopt;
  return p;
}

double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double loadAverage() {
  std::ifstream in("/proc/loadavg");
  double one_minute = 0;
  in >> one_minute;
  return one_minute;
}

// Fit v1 as it was before the protrusion objective and the speed work (issue 19): the excess
// volume alone, 40 000 grid and lattice points, 3 starts refined, every start through every
// coarse round, each finger fitted on its own. The code's own speed-ups (the per-block
// sphere table) apply to it as well, so this understates the gain.
void useFitV1(sg::fit::RobotFitOptions& options) {
  options.link.objective = sg::fit::FitObjective::Volume;
  options.link.volume_points = 40000;
  options.link.refine_samples = 40000;
  options.link.refined_starts = 3;
  options.link.halving = false;
  options.share_copies = false;
}

// Every moving body with geometry, the arms as `inspect` proposes them.
sg::fit::RobotFitOptions optionsFor(const sg::robot::RobotModel& model, GeometryKind kind) {
  sg::fit::RobotFitOptions options;
  options.geometry = kind;
  // Development knobs: the seed, the optimizer's starts, budgets and sample counts.
  if (const char* e = std::getenv("SG_BENCH_SEED")) options.seed = std::strtoull(e, nullptr, 10);
  if (const char* e = std::getenv("SG_BENCH_STARTS")) options.link.starts = std::atoi(e);
  if (const char* e = std::getenv("SG_BENCH_REFINED")) options.link.refined_starts = std::atoi(e);
  if (const char* e = std::getenv("SG_BENCH_SWAPS")) options.link.swaps = std::atoi(e);
  if (const char* e = std::getenv("SG_BENCH_JOINT")) options.link.joint = static_cast<sg::fit::JointOptimizer>(std::atoi(e));
  if (const char* e = std::getenv("SG_BENCH_SURFACE")) options.link.surface_samples = std::atoi(e);
  if (const char* e = std::getenv("SG_BENCH_LATTICE")) options.link.refine_samples = std::atoi(e);
  if (const char* e = std::getenv("SG_BENCH_VOLUME")) options.link.volume_points = std::atoi(e);
  if (const char* e = std::getenv("SG_BENCH_OBJECTIVE")) options.link.objective = sg::fit::parseFitObjective(e);
  if (const char* e = std::getenv("SG_BENCH_PRICE")) options.link.protrusion_price = std::atof(e);
  if (std::getenv("SG_BENCH_V1") != nullptr) useFitV1(options);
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

// Fits `urdf` (relative to SPHEREGUARD_ROBOTS, or "demo:" + a path in the source tree) once
// per iteration with the given budget; `adjust` changes the options further.
void fitRobotBenchmark(benchmark::State& state, const std::string& urdf, GeometryKind kind, SphereBudget budget,
                       int count, FitMethod method, const std::function<void(sg::fit::RobotFitOptions&)>& adjust = {}) {
  const auto path = robotFile(urdf);
  if (!path) {
    state.SkipWithError("SPHEREGUARD_ROBOTS not set or robot missing");
    return;
  }
  const auto model = sg::robot::RobotModel::load(*path);
  auto options = optionsFor(model, kind);
  options.budget = budget;
  options.count = count;
  options.method = method;
  if (adjust) adjust(options);
  sg::fit::SphereSet set;
  double cpu = 0;
  for (auto _ : state) {
    const double cpu_before = processCpuSeconds();
    set = sg::fit::fitRobot(model, options);
    cpu += processCpuSeconds() - cpu_before;
  }
  state.counters["cpu_seconds"] = cpu / static_cast<double>(state.iterations());
  state.counters["load_average"] = loadAverage();
  state.counters["excess_ratio"] = set.total.excess_ratio;
  state.counters["coverage"] = set.total.surface_coverage;
  state.counters["certified_gap_bound_mm"] = set.total.certified_gap_bound * 1000;
  state.counters["spheres"] = set.total.n;
  state.counters["protrusion_mm"] = set.total.protrusion_max * 1000;
  double off_base = 0;
  for (const auto& link : set.links) {
    state.counters["excess:" + link.link] = link.metrics.excess_ratio;
    state.counters["n:" + link.link] = link.metrics.n;
    state.counters["protrusion_mm:" + link.link] = link.metrics.protrusion_max * 1000;
    if (link.link != model.rootLink()) off_base = std::max(off_base, link.metrics.protrusion_max);
  }
  state.counters["protrusion_off_base_mm"] = off_base * 1000;
  state.SetLabel(method == FitMethod::Cylinder ? "cylinder" : "optimized");
}

FitMethod methodArg(int64_t arg) { return arg == 0 ? FitMethod::Optimized : FitMethod::Cylinder; }

// The Panda's frontier: range(0) spheres on every link, range(1) 0 optimized / 1 cylinder.
void BM_PandaPerLink(benchmark::State& state) {
  fitRobotBenchmark(state, "panda/franka_panda.urdf", GeometryKind::Collision, SphereBudget::PerLink,
                    static_cast<int>(state.range(0)), methodArg(state.range(1)));
}
BENCHMARK(BM_PandaPerLink)
    ->ArgsProduct({{4, 8, 16, 32}, {0, 1}})
    ->ArgNames({"per_link", "cylinder"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// The whole Panda at 8 per link, fit v1 (range(0) = 1) beside today's default (0), in one run.
void BM_PandaFitVersions(benchmark::State& state) {
  const bool v1 = state.range(0) == 1;
  fitRobotBenchmark(state, "panda/franka_panda.urdf", GeometryKind::Collision, SphereBudget::PerLink, 8,
                    FitMethod::Optimized, [&](sg::fit::RobotFitOptions& options) {
                      if (v1) useFitV1(options);
                    });
  state.SetLabel(v1 ? "fit v1" : "fit v2 (default)");
}
BENCHMARK(BM_PandaFitVersions)->Arg(1)->Arg(0)->ArgName("v1")->Unit(benchmark::kSecond)->Iterations(1);

// The frontier of total excess against the largest protrusion on the Panda: range(0) spheres
// per link (8, 16), range(1) the objective: 0 volume, 1 balanced, 2-5 protrusion with the cap
// at 0.2, 0.25, 0.3, 0.35 of each link's cylinder radius.
void BM_PandaProtrusionFrontier(benchmark::State& state) {
  const int variant = static_cast<int>(state.range(1));
  const double shares[] = {0.2, 0.25, 0.3, 0.35};
  std::string label;
  fitRobotBenchmark(state, "panda/franka_panda.urdf", GeometryKind::Collision, SphereBudget::PerLink,
                    static_cast<int>(state.range(0)), FitMethod::Optimized, [&](sg::fit::RobotFitOptions& options) {
                      if (variant == 0) options.link.objective = sg::fit::FitObjective::Volume;
                      if (variant == 1) options.link.objective = sg::fit::FitObjective::Balanced;
                      if (variant >= 2) {
                        options.link.objective = sg::fit::FitObjective::Protrusion;
                        options.link.protrusion_share = shares[variant - 2];
                      }
                    });
  label = variant == 0 ? "volume" : variant == 1 ? "balanced" : "protrusion, cap " + std::to_string(shares[variant - 2]).substr(0, 4) + " r_c";
  state.SetLabel(label);
}
BENCHMARK(BM_PandaProtrusionFrontier)
    ->ArgsProduct({{8, 16}, {0, 1, 2, 3, 4, 5}})
    ->ArgNames({"per_link", "objective"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// 88 spheres (8 per link on average) spread over the Panda's links by need.
void BM_PandaTotal88(benchmark::State& state) {
  fitRobotBenchmark(state, "panda/franka_panda.urdf", GeometryKind::Collision, SphereBudget::Total, 88,
                    methodArg(state.range(0)));
}
BENCHMARK(BM_PandaTotal88)->Arg(0)->Arg(1)->ArgName("cylinder")->Unit(benchmark::kSecond)->Iterations(1);

// The other robots at the paper's budget (10 spheres per arm) and at 8 per link; range(0)
// 0 optimized / 1 cylinder.
void BM_Robot(benchmark::State& state, const char* urdf, GeometryKind kind, SphereBudget budget, int count) {
  fitRobotBenchmark(state, urdf, kind, budget, count, methodArg(state.range(0)));
}
constexpr const char* kDemo = "demo:meshes/demo_dual_arm/demo_dual_arm.urdf";
constexpr const char* kBaxter = "baxter/baxter_description/urdf/baxter.urdf";
constexpr const char* kUr10e = "dual_ur10e/dual_ur10e.urdf";
#define SG_ROBOT_BENCHMARK(name, urdf, kind, budget, count)                                   \
  BENCHMARK_CAPTURE(BM_Robot, name, urdf, GeometryKind::kind, SphereBudget::budget, count) \
      ->Arg(0)                                                                             \
      ->Arg(1)                                                                             \
      ->ArgName("cylinder")                                                                \
      ->Unit(benchmark::kSecond)                                                           \
      ->Iterations(1)
SG_ROBOT_BENCHMARK(demo_10_per_arm, kDemo, Collision, PerArm, 10);
SG_ROBOT_BENCHMARK(demo_8_per_link, kDemo, Collision, PerLink, 8);
SG_ROBOT_BENCHMARK(baxter_visual_10_per_arm, kBaxter, Visual, PerArm, 10);
SG_ROBOT_BENCHMARK(baxter_visual_8_per_link, kBaxter, Visual, PerLink, 8);
SG_ROBOT_BENCHMARK(baxter_collision_10_per_arm, kBaxter, Collision, PerArm, 10);
SG_ROBOT_BENCHMARK(baxter_collision_8_per_link, kBaxter, Collision, PerLink, 8);
SG_ROBOT_BENCHMARK(dual_ur10e_10_per_arm, kUr10e, Collision, PerArm, 10);
SG_ROBOT_BENCHMARK(dual_ur10e_8_per_link, kUr10e, Collision, PerLink, 8);
#undef SG_ROBOT_BENCHMARK

// The derivative-free center search as one more start (range(0): CenterOptimizer; 5 = none,
// the default), Panda at 8 spheres per link.
void BM_PandaCenterSearch(benchmark::State& state) {
  const auto optimizer = static_cast<sg::fit::CenterOptimizer>(state.range(0));
  fitRobotBenchmark(state, "panda/franka_panda.urdf", GeometryKind::Collision, SphereBudget::PerLink, 8,
                    FitMethod::Optimized, [&](sg::fit::RobotFitOptions& options) { options.link.optimizer = optimizer; });
  state.SetLabel(sg::fit::centerOptimizerName(optimizer));
}
BENCHMARK(BM_PandaCenterSearch)->DenseRange(0, 5)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
