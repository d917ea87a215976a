// Cost of one controller tick against the exact mesh distance it replaces.
//   BM_Update/N          : Controller::update with N + N spheres on the synthetic two 7-DOF
//                          arms (FK and Jacobians included), in a posture where the repulsion
//                          and the guard are active (0.1 < β_min < β_guard).
//   BM_UpdatePaper/N     : the same in paper mode (no guard).
//   BM_FclMeshDistance   : FCL distance (BVHModel<OBBRSS>) between every left/right pair of
//                          link meshes (closed cylinders along the same links, ~320
//                          triangles each), same posture, FK included.
// Run: bench_runtime --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

#include "sphereguard/runtime/controller.h"
#include "runtime/test_models.h"

namespace {

using namespace sg::runtime;

// A posture (same for every benchmark) in which both sphere models are in the guard band.
std::array<JointVector, 2> benchPosture() {
  static const std::array<JointVector, 2> posture = [] {
    const ControllerModel coarse(sg::test::makeTwoArmModel(10));
    const ControllerModel fine(sg::test::makeTwoArmModel(64));
    Controller coarse_controller(coarse), fine_controller(fine);
    Input input = coarse_controller.makeInput();
    Output out = coarse_controller.makeOutput();
    std::mt19937_64 rng(1);
    for (int attempt = 0; attempt < 1000000; ++attempt) {
      for (int a = 0; a < 2; ++a) input.arms[static_cast<size_t>(a)].q = sg::test::randomConfiguration(coarse.arm(a), rng);
      coarse_controller.update(input, out);
      if (out.status != Status::Repulsing || out.diagnostics.pair.arm_b != kRight || out.diagnostics.beta_min < 0.1 ||
          out.diagnostics.beta_min > 0.28)
        continue;
      fine_controller.update(input, out);
      if (out.status != Status::Repulsing || out.diagnostics.beta_min > 0.28) continue;
      return std::array<JointVector, 2>{input.arms[0].q, input.arms[1].q};
    }
    throw std::runtime_error("no bench posture found");
  }();
  return posture;
}

void runUpdate(benchmark::State& state, sg::config::ControllerMode mode) {
  sg::config::ControlModel source = sg::test::makeTwoArmModel(static_cast<int>(state.range(0)), mode);
  // The same input every iteration would look like two arms making no progress, and after a
  // second the yielding layer would take over: a steady tick is measured without it.
  source.controller.yielding = false;
  const ControllerModel model(source);
  Controller controller(model);
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  const auto posture = benchPosture();
  for (int a = 0; a < 2; ++a) {
    input.arms[static_cast<size_t>(a)].q = posture[static_cast<size_t>(a)];
    input.arms[static_cast<size_t>(a)].twist << 0.1, 0.0, 0.05, 0.0, 0.0, 0.2;
  }
  controller.update(input, output);
  if (output.status != Status::Repulsing) state.SkipWithError("posture not repulsing");
  for (auto _ : state) {
    controller.update(input, output);
    benchmark::DoNotOptimize(output.qdot[0].data());
    benchmark::DoNotOptimize(output.qdot[1].data());
  }
  state.counters["beta_min"] = output.diagnostics.beta_min;
  state.counters["guard_pairs"] = output.diagnostics.guard_pair_count;
  state.counters["violations"] = output.diagnostics.guard_violations;
  state.counters["checked"] = output.diagnostics.guard_pairs_checked;
  state.counters["acted"] = output.diagnostics.guard_acted;
  state.counters["pairs"] = model.pairCount();
  state.counters["blocks"] = static_cast<double>(model.blocks().size());
  state.counters["groups"] = static_cast<double>(model.groups().size());
}

void BM_Update(benchmark::State& state) { runUpdate(state, sg::config::ControllerMode::Guarded); }
void BM_UpdatePaper(benchmark::State& state) { runUpdate(state, sg::config::ControllerMode::Paper); }
BENCHMARK(BM_Update)->Arg(10)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UpdatePaper)->Arg(10)->Arg(64)->Unit(benchmark::kMicrosecond);

// A closed cylinder of `radius` from z = 0 to z = length (the link in its own frame).
std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> cylinderMesh(double radius, double length, int sides, int rings) {
  std::vector<fcl::Vector3d> points;
  std::vector<fcl::Triangle> triangles;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < sides; ++s) {
      const double angle = 2 * M_PI * s / sides;
      points.emplace_back(radius * std::cos(angle), radius * std::sin(angle), length * r / rings);
    }
  const auto bottom = static_cast<int>(points.size());
  points.emplace_back(0, 0, 0);
  points.emplace_back(0, 0, length);
  auto at = [&](int r, int s) { return r * sides + (s % sides); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < sides; ++s) {
      triangles.emplace_back(at(r, s), at(r, s + 1), at(r + 1, s + 1));
      triangles.emplace_back(at(r, s), at(r + 1, s + 1), at(r + 1, s));
    }
  for (int s = 0; s < sides; ++s) {
    triangles.emplace_back(bottom, at(0, s + 1), at(0, s));
    triangles.emplace_back(bottom + 1, at(rings, s), at(rings, s + 1));
  }
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel();
  model->addSubModel(points, triangles);
  model->endModel();
  return model;
}

void BM_FclMeshDistance(benchmark::State& state) {
  const ControllerModel model(sg::test::makeTwoArmModel(10));
  const auto posture = benchPosture();
  const auto& lengths = sg::test::syntheticLinkLengths();
  // Link k (frame k) spans z ∈ [0, lengths[k−1]] of its frame; radius 0.05 like the synthetic
  // arm's links (its spheres have r = 0.06).
  std::array<std::vector<std::unique_ptr<fcl::CollisionObjectd>>, 2> links;
  std::size_t triangles = 0;
  for (int a = 0; a < 2; ++a)
    for (int k = 1; k <= 7; ++k) {
      auto mesh = cylinderMesh(0.05, lengths[static_cast<size_t>(k - 1)], 32, 4);
      triangles += static_cast<std::size_t>(mesh->num_tris);
      links[static_cast<size_t>(a)].push_back(std::make_unique<fcl::CollisionObjectd>(mesh));
    }
  std::array<sg::kin::ChainPose, 2> poses = {sg::kin::ChainPose(7), sg::kin::ChainPose(7)};
  double min_distance = 0;
  for (auto _ : state) {
    for (int a = 0; a < 2; ++a) {
      model.arm(a).chain.forward(posture[static_cast<size_t>(a)], poses[static_cast<size_t>(a)]);
      for (int k = 1; k <= 7; ++k) {
        auto& object = *links[static_cast<size_t>(a)][static_cast<size_t>(k - 1)];
        object.setTransform(poses[static_cast<size_t>(a)].frames[static_cast<size_t>(k)]);
        object.computeAABB();
      }
    }
    min_distance = std::numeric_limits<double>::infinity();
    for (const auto& left : links[0])
      for (const auto& right : links[1]) {
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        fcl::distance(left.get(), right.get(), request, result);
        min_distance = std::min(min_distance, result.min_distance);
      }
    benchmark::DoNotOptimize(min_distance);
  }
  state.counters["min_distance_m"] = min_distance;
  state.counters["triangles_per_link"] = static_cast<double>(triangles) / 14.0;
}
BENCHMARK(BM_FclMeshDistance)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
