// The guard's promise (guard.h) as a property of whole ticks: random configurations of the
// synthetic two-arm robot (arms that can fold onto themselves, so intra-arm pairs come
// close too), random plans up to and beyond the joint velocity limits, and after each tick
// EVERY evaluated pair (left/right, arm/body, intra-arm; guarded or not) recomputed from
// scratch at t = dt (on time) and t = 2·dt (one tick late). No pair may go from above the
// clearance to contact, and none may lose more than the promised fraction of its gap above
// the clearance. The same ticks under the paper's controller show the test has teeth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "sphereguard/runtime/controller.h"
#include "runtime/test_models.h"

namespace sg::runtime {
namespace {

// Under the sanitizers the property is checked on an eighth of the ticks: that build looks
// for memory and undefined-behaviour errors, which the first ticks already exercise, and
// the full count (the statistics) is the plain build's job.
#if defined(__SANITIZE_ADDRESS__) || (defined(__has_feature) && __has_feature(address_sanitizer))
constexpr long kTickDivisor = 8;
#else
constexpr long kTickDivisor = 1;
#endif

long propertyTicks() {
  if (const char* text = std::getenv("SPHEREGUARD_PROPERTY_TICKS")) return std::max(1L, std::atol(text));
  return 1'000'000 / kTickDivisor;
}

struct ArmCenters {
  std::array<Eigen::Matrix3Xd, kArmCount> arms;
};

// Forward kinematics from scratch (not the controller's workspace).
ArmCenters centersAt(const ControllerModel& model, const std::array<JointVector, 2>& q) {
  ArmCenters centers;
  for (int a = 0; a < kArmCount; ++a) {
    const ModelArm& arm = model.arm(a);
    kin::ChainPose pose(arm.chain.dof());
    arm.chain.forward(q[static_cast<size_t>(a)], pose);
    centers.arms[static_cast<size_t>(a)].resize(3, static_cast<Eigen::Index>(arm.spheres.size()));
    for (size_t s = 0; s < arm.spheres.size(); ++s)
      centers.arms[static_cast<size_t>(a)].col(static_cast<Eigen::Index>(s)) =
          pose.frames[static_cast<size_t>(arm.spheres[s].frame)] * arm.spheres[s].center;
  }
  return centers;
}

double gapOf(const ControllerModel& model, const SpherePair& pair, const ArmCenters& centers) {
  const Eigen::Vector3d a = centers.arms[static_cast<size_t>(pair.arm_a)].col(pair.sphere_a);
  const double r_a = model.arm(pair.arm_a).spheres[static_cast<size_t>(pair.sphere_a)].radius;
  if (pair.arm_b == kBodyArm) {
    const ModelBodySphere& body = model.body()[static_cast<size_t>(pair.sphere_b)];
    return (a - body.center).norm() - r_a - body.radius;
  }
  const Eigen::Vector3d b = centers.arms[static_cast<size_t>(pair.arm_b)].col(pair.sphere_b);
  return (a - b).norm() - r_a - model.arm(pair.arm_b).spheres[static_cast<size_t>(pair.sphere_b)].radius;
}

// A random plan for arm `a` at q: Cartesian at the speeds of a fast arm (2.5 m/s, 6 rad/s
// per axis), or the twist of joint speeds up to 1.5× the velocity limits.
Twist randomPlan(const ControllerModel& model, int a, const JointVector& q, bool cartesian, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Twist twist;
  if (cartesian) {
    for (int c = 0; c < 3; ++c) twist[c] = 2.5 * unit(rng);
    for (int c = 3; c < 6; ++c) twist[c] = 6.0 * unit(rng);
    return twist;
  }
  JointVector qdot(model.dof(a));
  for (int j = 0; j < qdot.size(); ++j) qdot[j] = 1.5 * model.arm(a).max_velocity[j] * unit(rng);
  return test::tipJacobianAt(model.arm(a), q) * qdot;
}

config::ControlModel propertyModel(config::ControllerMode mode) {
  config::ControlModel source = test::makeTwoArmModel(10, mode, 2.7);
  source.controller.intra_arm_pairs = true;
  source.controller.body_pairs = true;
  source.controller.guard_clearance = 0.01;
  return source;
}

struct Counts {
  long ticks = 0, pair_checks = 0;
  long near_pairs = 0;                // pairs within 5 cm of the clearance before the tick
  std::array<long, 3> near_by_kind{};  // cross, intra-arm, body
  long crossings = 0;                 // above the clearance → gap ≤ 0 (on time or late)
  long promise_breaks = 0;            // lost more than k of the gap above the clearance
  long inside_closings = 0;           // at or inside the clearance and got closer
  long guard_ticks = 0, scaled_ticks = 0, stopped_ticks = 0;
  long multi_pair_ticks = 0;          // ≥ 2 violations held by the QP without any scaling
  int most_guarded = 0;
  double worst_ratio = 1e9;           // min (d_next − c)/(d − c) over pairs above the clearance
  long paper_crossings = 0;           // the paper's command on the same ticks
};

TEST(RuntimeGuardProperty, NoPairGoesFromAboveTheClearanceToContact) {
  const ControllerModel model(propertyModel(config::ControllerMode::Guarded));
  const ControllerModel paper_model(propertyModel(config::ControllerMode::Paper));
  ASSERT_GT(model.pairCount(PairKind::IntraArm), 0);
  Controller guarded(model), paper(paper_model);
  Input input = guarded.makeInput();
  Output out = guarded.makeOutput(), paper_out = paper.makeOutput();
  std::mt19937_64 rng(2026);
  const double dt = model.dt();
  const double k = model.options().guard_gain;
  const double clearance = model.parameters().guard_clearance;
  Counts counts;
  const long ticks = propertyTicks();
  for (long tick = 0; tick < ticks; ++tick) {
    for (int a = 0; a < kArmCount; ++a) {
      ArmInput& arm = input.arms[static_cast<size_t>(a)];
      arm.q = test::randomConfiguration(model.arm(a), rng);
      arm.twist = randomPlan(model, a, arm.q, tick % 2 == 0, rng);
    }
    guarded.update(input, out);
    paper.update(input, paper_out);
    ++counts.ticks;
    counts.guard_ticks += out.diagnostics.guard_acted;
    counts.scaled_ticks += out.diagnostics.guard_acted && out.diagnostics.guard_scale < 1.0;
    counts.stopped_ticks += out.status == Status::Stopped;
    counts.most_guarded = std::max(counts.most_guarded, out.diagnostics.guard_pair_count);
    counts.multi_pair_ticks += out.diagnostics.guard_violations >= 2 && out.diagnostics.guard_scale == 1.0;

    const std::array<JointVector, 2> q{input.arms[0].q, input.arms[1].q};
    const ArmCenters now = centersAt(model, q);
    const ArmCenters on_time = centersAt(model, {q[0] + dt * out.qdot[0], q[1] + dt * out.qdot[1]});
    const ArmCenters late = centersAt(model, {q[0] + 2 * dt * out.qdot[0], q[1] + 2 * dt * out.qdot[1]});
    const ArmCenters paper_next = centersAt(model, {q[0] + dt * paper_out.qdot[0], q[1] + dt * paper_out.qdot[1]});
    for (const PairBlock& block : model.blocks()) {
      for (int p = block.begin; p < block.end; ++p) {
        const SpherePair& pair = model.pairs()[static_cast<size_t>(p)].pair;
        const double d = gapOf(model, pair, now);
        ++counts.pair_checks;
        if (d - clearance < 0.05) {
          ++counts.near_pairs;
          ++counts.near_by_kind[static_cast<size_t>(block.kind)];
        }
        const double d1 = gapOf(model, pair, on_time), d2 = gapOf(model, pair, late);
        if (d > clearance) {
          if (!(d1 > 0.0) || !(d2 > 0.0)) {
            ++counts.crossings;
            ADD_FAILURE() << "tick " << tick << " pair " << pair.arm_a << ":" << pair.sphere_a << " " << pair.arm_b
                          << ":" << pair.sphere_b << " gap " << d << " -> " << d1 << " (late " << d2 << ")";
          }
          const double bound = (1 - k) * (d - clearance) * (1 - 1e-9);
          if (d1 - clearance < bound || d2 - clearance < bound) ++counts.promise_breaks;
          if (d - clearance < 0.05)
            counts.worst_ratio = std::min(counts.worst_ratio, (std::min(d1, d2) - clearance) / (d - clearance));
          if (gapOf(model, pair, paper_next) <= 0.0) ++counts.paper_crossings;
        } else if (d1 < d - 1e-12 || d2 < d - 1e-12) {
          ++counts.inside_closings;
        }
      }
    }
  }
  std::printf(
      "guard property: %ld ticks, %ld pair checks, %ld pairs within 5 cm of the clearance (cross %ld, intra-arm %ld, "
      "body %ld); %ld crossed to contact, %ld broke the promise, %ld inside the clearance got closer; worst (d'-c)/(d-c) "
      "%.4f (bound %.2f); guard acted on %ld ticks (%ld scaled, %ld stopped, %ld held >= 2 violations unscaled, most "
      "pairs %d); paper command on the same ticks: %ld pairs crossed to contact in one tick\n",
      counts.ticks, counts.pair_checks, counts.near_pairs, counts.near_by_kind[0], counts.near_by_kind[1],
      counts.near_by_kind[2], counts.crossings, counts.promise_breaks, counts.inside_closings, counts.worst_ratio, 1 - k,
      counts.guard_ticks, counts.scaled_ticks, counts.stopped_ticks, counts.multi_pair_ticks, counts.most_guarded,
      counts.paper_crossings);
  EXPECT_EQ(counts.crossings, 0);
  EXPECT_EQ(counts.promise_breaks, 0);
  EXPECT_EQ(counts.inside_closings, 0);
  // The run must have been hard: many near pairs of every kind, and a paper command that
  // would have let pairs through.
  EXPECT_GT(counts.near_by_kind[0], ticks / 10);
  EXPECT_GT(counts.near_by_kind[1], 0);
  EXPECT_GT(counts.near_by_kind[2], 0);
  EXPECT_GT(counts.paper_crossings, 0);
  // Several pairs at once, held by the QP rather than by stopping (a guard limited to one pair
  // would have to scale every such tick).
  EXPECT_GE(counts.most_guarded, 4);
  EXPECT_GT(counts.multi_pair_ticks, 0);
  EXPECT_LT(counts.scaled_ticks, counts.guard_ticks / 100);
}

// With acceleration limits the arm cannot stop at once (guard.h): closed-loop episodes from
// rest, each tick's command following from the last, with random plans that change every
// few ticks (so the previous commands are random too). After every tick each pair is
// checked along the whole braking path of the command: held for one tick (and for one late
// tick), then every joint decelerating in proportion to zero, none above its limit. No pair
// may go from above the clearance to contact anywhere on it, and every command must respect
// the limits.
long brakingTicks() {
  if (const char* text = std::getenv("SPHEREGUARD_PROPERTY_TICKS")) return std::max(1L, std::atol(text) / 2);
  return 500'000 / kTickDivisor;
}

TEST(RuntimeGuardProperty, BrakingPathsStayClearUnderAccelerationLimits) {
  config::ControlModel source = propertyModel(config::ControllerMode::Guarded);
  constexpr double kAcceleration = 8.0;  // rad/s²: from the 2 rad/s limit to rest in 0.25 s
  test::setAccelerationLimits(source, kAcceleration);
  const ControllerModel model(source);
  Controller controller(model);
  Input input = controller.makeInput();
  Output out = controller.makeOutput();
  std::mt19937_64 rng(4048);
  const double dt = model.dt();
  const double clearance = model.parameters().guard_clearance;
  constexpr int kEpisodeTicks = 250;
  constexpr int kPathSamples = 12;
  long ticks = 0, crossings = 0, limit_breaks = 0, near_pairs = 0, braked_ticks = 0, guard_ticks = 0;
  long moving_ticks = 0;  // ticks whose previous command could not stop within one tick
  double worst_gap = 1e9, largest_step = 0, longest_stop = 0;
  std::array<JointVector, 2> q, previous;
  const long total = brakingTicks();
  while (ticks < total) {
    controller.reset();
    for (int a = 0; a < kArmCount; ++a) {
      q[static_cast<size_t>(a)] = test::randomConfiguration(model.arm(a), rng);
      previous[static_cast<size_t>(a)].setZero(model.dof(a));
    }
    for (int t = 0; t < kEpisodeTicks && ticks < total; ++t, ++ticks) {
      for (int a = 0; a < kArmCount; ++a) {
        ArmInput& arm = input.arms[static_cast<size_t>(a)];
        arm.q = q[static_cast<size_t>(a)];
        if (t % 15 == 0) arm.twist = randomPlan(model, a, arm.q, (t / 15 + a) % 2 == 0, rng);
      }
      controller.update(input, out);
      guard_ticks += out.diagnostics.guard_acted;
      braked_ticks += out.status == Status::Stopped;
      double stop_time = 0, previous_stop = 0;
      for (int a = 0; a < kArmCount; ++a) {
        const JointVector& qdot = out.qdot[static_cast<size_t>(a)];
        const JointVector step = qdot - previous[static_cast<size_t>(a)];
        for (Eigen::Index j = 0; j < qdot.size(); ++j) {
          largest_step = std::max(largest_step, std::abs(step[j]) / dt);
          if (std::abs(step[j]) > kAcceleration * dt * (1 + 1e-9) + 1e-12 ||
              std::abs(qdot[j]) > model.arm(a).max_velocity[j] * (1 + 1e-9))
            ++limit_breaks;
          stop_time = std::max(stop_time, std::abs(qdot[j]) / kAcceleration);
          previous_stop = std::max(previous_stop, std::abs(previous[static_cast<size_t>(a)][j]) / kAcceleration);
        }
      }
      moving_ticks += previous_stop > dt;
      longest_stop = std::max(longest_stop, stop_time);
      // The path: q + τ·q̇ for τ up to 2·dt (a late tick) + T/2 (proportional braking).
      const ArmCenters now = centersAt(model, q);
      const double reach = 2 * dt + 0.5 * stop_time;
      std::vector<ArmCenters> path;
      for (int i = 1; i <= kPathSamples; ++i) {
        const double tau = reach * i / kPathSamples;
        path.push_back(centersAt(model, {q[0] + tau * out.qdot[0], q[1] + tau * out.qdot[1]}));
      }
      path.push_back(centersAt(model, {q[0] + dt * out.qdot[0], q[1] + dt * out.qdot[1]}));
      for (const PairBlock& block : model.blocks())
        for (int p = block.begin; p < block.end; ++p) {
          const SpherePair& pair = model.pairs()[static_cast<size_t>(p)].pair;
          const double d = gapOf(model, pair, now);
          if (!(d > clearance)) continue;
          near_pairs += d - clearance < 0.05;
          for (const ArmCenters& at : path) {
            const double along = gapOf(model, pair, at);
            if (d - clearance < 0.05) worst_gap = std::min(worst_gap, along);
            if (!(along > 0.0)) {
              ++crossings;
              ADD_FAILURE() << "tick " << ticks << " pair " << pair.arm_a << ":" << pair.sphere_a << " " << pair.arm_b
                            << ":" << pair.sphere_b << " gap " << d << " -> " << along << " on the braking path";
              break;
            }
          }
        }
      // The sim's step: the command held for one tick.
      for (int a = 0; a < kArmCount; ++a) {
        previous[static_cast<size_t>(a)] = out.qdot[static_cast<size_t>(a)];
        q[static_cast<size_t>(a)] += dt * out.qdot[static_cast<size_t>(a)];
      }
    }
  }
  std::printf(
      "braking property: %ld ticks in episodes of %d, %ld with a previous command that could not stop within a tick, "
      "%ld pairs within 5 cm of the clearance; %ld crossed to contact on a braking path, %ld commands above a limit; "
      "smallest gap on a path %.4f m; largest joint acceleration %.3f rad/s^2 (limit %.1f), longest stop %.3f s; guard "
      "acted on %ld ticks, fell back to braking on %ld\n",
      ticks, kEpisodeTicks, moving_ticks, near_pairs, crossings, limit_breaks, worst_gap, largest_step, kAcceleration,
      longest_stop, guard_ticks, braked_ticks);
  EXPECT_EQ(crossings, 0);
  EXPECT_EQ(limit_breaks, 0);
  // Hard enough: arms that were moving fast near each other, and a guard that had to act.
  EXPECT_GT(moving_ticks, ticks / 2);
  EXPECT_GT(near_pairs, ticks / 10);
  EXPECT_GT(guard_ticks, ticks / 20);
}

}  // namespace
}  // namespace sg::runtime
