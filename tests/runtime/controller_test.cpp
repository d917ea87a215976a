// The controller end to end on models small enough to compute by hand (two sliders) and
// on the synthetic 7-DOF two-arm robot.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>

#include "sphereguard/common/error.h"
#include "sphereguard/runtime/controller.h"
#include "sphereguard/runtime/formulas.h"
#include "runtime/test_models.h"

namespace sg::runtime {
namespace {

constexpr double kDamped = 1.0025;  // 1 + λ² for λ = 0.05: J⁺ of the slider's (0,1,0) is (0,1,0)/1.0025

struct Sliders {
  explicit Sliders(config::ControllerMode mode = config::ControllerMode::Paper) : Sliders(test::makeSliderModel(mode)) {}
  explicit Sliders(const config::ControlModel& model, const RuntimeOptions& options = {})
      : controller(ControllerModel(model, options)), input(controller.makeInput()), output(controller.makeOutput()) {}
  Status run(double q_left, double q_right, const Twist& left = Twist::Zero(), const Twist& right = Twist::Zero()) {
    input.arms[kLeft].q[0] = q_left;
    input.arms[kRight].q[0] = q_right;
    input.arms[kLeft].twist = left;
    input.arms[kRight].twist = right;
    return controller.update(input, output);
  }
  double left() const { return output.qdot[kLeft][0]; }
  double right() const { return output.qdot[kRight][0]; }
  double repulsion(int arm) const { return controller.workspace().arms[static_cast<size_t>(arm)].qdot_repulsion[0]; }
  Controller controller;
  Input input;
  Output output;
};

using test::linear;

TEST(RuntimeController, IndexAndFreeMotionOnSliders) {
  Sliders s;
  EXPECT_EQ(s.run(0, 0, linear(0, 0.1, 0), linear(0, 0.1, 0)), Status::Ok);
  EXPECT_NEAR(s.output.diagnostics.beta_min, (0.6 - 0.25) / 0.15, 1e-12);
  EXPECT_EQ(s.output.diagnostics.pair, (SpherePair{kLeft, 0, kRight, 0}));
  EXPECT_EQ(s.output.diagnostics.repulsive_speed, 0.0);
  EXPECT_NEAR(s.left(), 0.1 / kDamped, 1e-12);
  EXPECT_NEAR(s.right(), 0.1 / kDamped, 1e-12);
  // β = 1.2: still outside the zone, no repulsion.
  EXPECT_EQ(s.run(-0.17, 0, linear(0, 0.1, 0)), Status::Ok);
  EXPECT_NEAR(s.output.diagnostics.beta_min, 1.2, 1e-9);
  EXPECT_EQ(s.repulsion(kLeft), 0.0);
}

TEST(RuntimeController, SigmoidAndDirectionsOnSliders) {
  Sliders s;
  // q_L = −0.275: centers 0.325 apart, β = (0.325 − 0.25)/0.15 = 1/2, v = V_max/2.
  EXPECT_EQ(s.run(-0.275, 0, linear(0, 0.2, 0)), Status::Repulsing);
  EXPECT_NEAR(s.output.diagnostics.beta_min, 0.5, 1e-12);
  EXPECT_NEAR(s.output.diagnostics.repulsive_speed, 0.125, 1e-12);
  // Left pushed along +y (away from the right arm), right along −y.
  EXPECT_NEAR(s.repulsion(kLeft), 0.125 / kDamped, 1e-12);
  EXPECT_NEAR(s.repulsion(kRight), -0.125 / kDamped, 1e-12);
  // β = 0.2: v = V_max/(1 + e^{(0.4 − 1)·6}).
  s.run(-0.32, 0, linear(0, 0.2, 0));
  EXPECT_NEAR(s.output.diagnostics.beta_min, 0.2, 1e-9);
  EXPECT_NEAR(s.output.diagnostics.repulsive_speed, 0.25 / (1 + std::exp(-0.6 * 6)), 1e-9);
}

TEST(RuntimeController, ProjectionGammaZeroHalfPiPiOnSliders) {
  Sliders s;
  const double rep = 0.125 / kDamped;  // ẋ_rep,lin of the left arm along +y at β = 1/2
  // γ = 0: plan along +y, s = 1 + rep/0.2 > 1.
  s.run(-0.275, 0, linear(0, 0.2, 0), linear(0.1, 0, 0));
  EXPECT_NEAR(s.output.diagnostics.arms[kLeft].gamma, 0.0, 1e-9);
  EXPECT_NEAR(s.output.diagnostics.arms[kLeft].s, 1 + rep / 0.2, 1e-12);
  EXPECT_GT(s.output.diagnostics.arms[kLeft].s, 1.0);
  EXPECT_NEAR(s.left(), (1 + rep / 0.2) * 0.2 / kDamped, 1e-12);
  // γ = π/2: plan along x, s = 1 exactly, and the slider (which cannot move in x) gets 0.
  s.run(-0.275, 0, linear(0.2, 0, 0), linear(0.1, 0, 0));
  EXPECT_NEAR(s.output.diagnostics.arms[kLeft].gamma, M_PI / 2, 1e-12);
  EXPECT_NEAR(s.output.diagnostics.arms[kLeft].s, 1.0, 1e-15);
  EXPECT_NEAR(s.left(), 0.0, 1e-15);
  // γ = π: plan toward the other arm, s = 1 − rep/0.2 < 1.
  s.run(-0.275, 0, linear(0, -0.2, 0), linear(0.1, 0, 0));
  EXPECT_NEAR(s.output.diagnostics.arms[kLeft].gamma, M_PI, 1e-9);
  EXPECT_NEAR(s.output.diagnostics.arms[kLeft].s, 1 - rep / 0.2, 1e-12);
  EXPECT_LT(s.output.diagnostics.arms[kLeft].s, 1.0);
  EXPECT_NEAR(s.left(), -(1 - rep / 0.2) * 0.2 / kDamped, 1e-12);
  // A slow plan against a strong repulsion reverses: s < 0, the arm backs away.
  s.run(-0.275, 0, linear(0, -0.05, 0), linear(0.1, 0, 0));
  EXPECT_LT(s.output.diagnostics.arms[kLeft].s, 0.0);
  EXPECT_GT(s.left(), 0.0);
}

TEST(RuntimeController, ArmAtRestGetsTheRepulsionDirectly) {
  Sliders s;
  s.run(-0.275, 0, Twist::Zero(), linear(0, 0.3, 0));
  EXPECT_TRUE(s.output.diagnostics.arms[kLeft].at_rest);
  EXPECT_FALSE(s.output.diagnostics.arms[kRight].at_rest);
  EXPECT_NEAR(s.left(), 0.125 / kDamped, 1e-12);
  // An angular-only plan at rest is still tracked (J_e⁺ẋ_o), here it cannot move a slider.
  Twist spin = Twist::Zero();
  spin[5] = 1.0;
  s.run(-0.275, 0, spin, linear(0, 0.3, 0));
  EXPECT_TRUE(s.output.diagnostics.arms[kLeft].at_rest);
  EXPECT_NEAR(s.left(), 0.125 / kDamped, 1e-12);
}

TEST(RuntimeController, PredictedCollisionDropsThePlanAndRepulsesAtVmax) {
  Sliders s;
  // Centers 0.2 apart, radii sum 0.25: β = −1/3. The plan pushes further in; it is ignored.
  EXPECT_EQ(s.run(-0.4, 0, linear(0, -1, 0), linear(0, 1, 0)), Status::PredictedCollision);
  EXPECT_NEAR(s.output.diagnostics.beta_min, -1.0 / 3, 1e-12);
  // The sigmoid all the way down (no jump to V_max at β = 0): V_max/(1 + e^{(2β − 1)α}).
  const double v = 0.25 / (1 + std::exp((-2.0 / 3 - 1) * 6));
  EXPECT_NEAR(s.output.diagnostics.repulsive_speed, v, 1e-15);
  EXPECT_NEAR(s.left(), v / kDamped, 1e-12);
  EXPECT_NEAR(s.right(), -v / kDamped, 1e-12);
}

// Overlapping spheres (β ≤ 0) in either mode: the status says so, the command is the
// repulsion alone (whatever the plan asks), finite, and in guarded mode it never closes the
// touching pair's gap further.
TEST(RuntimeController, OverlapIsReportedAndAnswersWithRepulsionOnlyInBothModes) {
  Sliders guarded(config::ControllerMode::Guarded);
  EXPECT_EQ(guarded.run(-0.4, 0, linear(0, -1, 0), linear(0, 1, 0)), Status::PredictedCollision);
  const double v = 0.25 / (1 + std::exp((-2.0 / 3 - 1) * 6));
  EXPECT_NEAR(guarded.left(), v / kDamped, 1e-12);
  EXPECT_NEAR(guarded.right(), -v / kDamped, 1e-12);

  for (auto mode : {config::ControllerMode::Paper, config::ControllerMode::Guarded}) {
    const ControllerModel model(test::makeTwoArmModel(10, mode));
    Controller controller(model);
    Input input = controller.makeInput();
    Output output = controller.makeOutput();
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int overlaps = 0;
    for (int attempt = 0; attempt < 20000 && overlaps < 200; ++attempt) {
      for (int a = 0; a < 2; ++a) {
        input.arms[static_cast<size_t>(a)].q = test::randomConfiguration(model.arm(a), rng);
        input.arms[static_cast<size_t>(a)].twist.setZero();
      }
      if (controller.update(input, output) != Status::PredictedCollision) continue;
      ++overlaps;
      ASSERT_LE(output.diagnostics.beta_min, 0.0);
      const std::array<JointVector, 2> at_rest{output.qdot[0], output.qdot[1]};
      for (int a = 0; a < 2; ++a)
        for (int c = 0; c < 6; ++c) input.arms[static_cast<size_t>(a)].twist[c] = unit(rng);
      ASSERT_EQ(controller.update(input, output), Status::PredictedCollision);
      for (int a = 0; a < 2; ++a) {
        ASSERT_TRUE(output.qdot[static_cast<size_t>(a)].allFinite());
        EXPECT_EQ(output.qdot[static_cast<size_t>(a)], at_rest[static_cast<size_t>(a)]) << "the plan changed the command";
      }
      const SpherePair pair = output.diagnostics.pair;
      if (mode != config::ControllerMode::Guarded || pair.arm_b != kRight) continue;
      // First-order rate of the touching pair's gap under the command.
      const double h = 1e-7;
      const std::array<JointVector, 2> q{input.arms[0].q, input.arms[1].q};
      const std::array<JointVector, 2> moved{q[0] + h * output.qdot[0], q[1] + h * output.qdot[1]};
      EXPECT_GE((test::pairGap(model, pair, moved) - test::pairGap(model, pair, q)) / h, -1e-6);
    }
    EXPECT_GE(overlaps, 50) << "too few overlapping configurations to say anything";
  }
}

TEST(RuntimeController, VelocityAndPositionLimits) {
  Sliders s;
  s.run(0, 0, linear(0, 5, 0), linear(0, -5, 0));
  EXPECT_NEAR(s.left(), 1.0, 1e-12);
  EXPECT_NEAR(s.right(), -1.0, 1e-12);
  EXPECT_NEAR(s.output.diagnostics.arms[kLeft].velocity_scale, kDamped / 5, 1e-12);
  // 0.01 from the upper limit at 50 Hz: at most 0.5 m/s.
  s.run(0.49, 0, linear(0, 0.9, 0));
  EXPECT_NEAR(s.left(), 0.5, 1e-12);
  EXPECT_LE(0.49 + s.left() / 50.0, 0.5 + 1e-12);
  // At the limit: zero toward it, free away from it.
  s.run(0.5, 0, linear(0, 0.9, 0));
  EXPECT_NEAR(s.left(), 0.0, 1e-15);
  s.run(0.5, 0, linear(0, -0.3, 0));
  EXPECT_NEAR(s.left(), -0.3 / kDamped, 1e-12);
}

// all_active_pairs: the repulsion summed over every pair with β < 1, by hand. The left slider
// carries a second sphere 0.15 m above the first; both are moved by the slide (J_c = (0, 1, 0)),
// so q̇_rep,L = Σ v(β_ij)·u_ij,y/(1 + λ²) and q̇_rep,R = −the same.
TEST(RuntimeController, AllActivePairsSumsEveryRepulsionOnce) {
  config::ControlModel source = test::makeSliderModel(config::ControllerMode::Paper);
  config::ControlSphere upper = source.arms[0].spheres[0];
  upper.center = Eigen::Vector3d(0, 0, 0.15);
  source.arms[0].spheres.push_back(upper);
  source.controller.all_active_pairs = true;
  source.controller.body_pairs = false;
  auto sigmoid = [](double beta) { return beta < 1 ? 0.25 / (1 + std::exp((2 * beta - 1) * 6)) : 0.0; };
  for (const double q_left : {-0.23, -0.3}) {
    Sliders s(source);
    s.run(q_left, 0, linear(0, 0.2, 0));
    const double y = 0.6 + q_left;                  // the centers' y distance
    const double high = std::hypot(y, 0.15);        // the upper sphere's center distance
    const double v_low = sigmoid((y - 0.25) / 0.15), v_high = sigmoid((high - 0.25) / 0.15);
    ASSERT_GT(v_low, 0.0);
    ASSERT_GT(v_high, 0.0);
    const double expected = (v_low + v_high * y / high) / kDamped;
    EXPECT_NEAR(s.repulsion(kLeft), expected, 1e-12) << q_left;
    EXPECT_NEAR(s.repulsion(kRight), -expected, 1e-12) << q_left;
    // Without the option only the closest pair repels.
    config::ControlModel single = source;
    single.controller.all_active_pairs = false;
    Sliders closest(single);
    closest.run(q_left, 0, linear(0, 0.2, 0));
    EXPECT_NEAR(closest.repulsion(kLeft), v_low / kDamped, 1e-12) << q_left;
  }
}

// The reach of every sphere (the guard's curvature bound and speed bound) is at least the
// distance from its center to every joint axis point before it, in any configuration.
TEST(RuntimeModel, SphereReachBoundsTheDistanceToEveryJoint) {
  for (const auto& source : {test::makeTwoArmModel(10), test::makeTwoArmModel(30, config::ControllerMode::Guarded, 2.7)}) {
    const ControllerModel model(source);
    std::mt19937_64 rng(41);
    for (int a = 0; a < 2; ++a) {
      const ModelArm& arm = model.arm(a);
      std::vector<double> largest(arm.spheres.size(), 0.0);
      for (int trial = 0; trial < 2000; ++trial) {
        const JointVector q = test::randomConfiguration(arm, rng);
        kin::ChainPose pose(arm.chain.dof());
        arm.chain.forward(q, pose);
        for (size_t s = 0; s < arm.spheres.size(); ++s) {
          const Eigen::Vector3d p = pose.frames[static_cast<size_t>(arm.spheres[s].frame)] * arm.spheres[s].center;
          for (int k = 0; k < arm.spheres[s].frame; ++k)
            largest[s] = std::max(largest[s], (p - pose.origins.col(k)).norm());
        }
      }
      for (size_t s = 0; s < arm.spheres.size(); ++s) {
        EXPECT_GE(arm.spheres[s].reach, largest[s] - 1e-12) << arm.spheres[s].link;
        // and it is the chain's length, not a loose constant: within the bend of the arm
        EXPECT_LE(arm.spheres[s].reach, largest[s] * 1.6 + 1e-9) << arm.spheres[s].link;
      }
    }
  }
}

TEST(RuntimeController, InvalidInputGivesZeroCommand) {
  Sliders s;
  auto expectInvalid = [&](Status status) {
    EXPECT_EQ(status, Status::InvalidInput);
    EXPECT_EQ(s.left(), 0.0);
    EXPECT_EQ(s.right(), 0.0);
  };
  expectInvalid(s.run(std::nan(""), 0, linear(0, 0.1, 0), linear(0, 0.1, 0)));
  expectInvalid(s.run(0, 0, linear(0, std::numeric_limits<double>::infinity(), 0), linear(0, 0.1, 0)));
  expectInvalid(s.run(0.6, 0, linear(0, 0.1, 0), linear(0, 0.1, 0)));   // beyond limit + tolerance
  expectInvalid(s.run(0, -0.52, linear(0, 0.1, 0), linear(0, 0.1, 0)));
  EXPECT_EQ(s.run(0.505, 0, linear(0, -0.1, 0)), Status::Ok);            // within the tolerance
  s.input.arms[kLeft].q.resize(2);
  s.input.arms[kLeft].q.setZero();
  expectInvalid(s.controller.update(s.input, s.output));
}

TEST(RuntimeController, GuardKeepsTheGapOnSliders) {
  Sliders paper(config::ControllerMode::Paper);
  Sliders guarded(config::ControllerMode::Guarded);
  // Gap 0.04, both arms driven into each other at 1 m/s.
  const double q_left = -0.31;
  const double gap = 0.6 + q_left - 0.25;
  paper.run(q_left, 0, linear(0, -1, 0), linear(0, 1, 0));
  const double dt = 1.0 / 50;
  const double horizon = 2 * dt;  // one late tick allowed
  const double paper_next = gap + dt * (paper.left() - paper.right());
  EXPECT_LT(paper_next, 0.5 * gap);  // paper would close more than half the gap in a tick
  EXPECT_FALSE(paper.output.diagnostics.guard_acted);

  guarded.run(q_left, 0, linear(0, -1, 0), linear(0, 1, 0));
  EXPECT_TRUE(guarded.output.diagnostics.guard_acted);
  EXPECT_EQ(guarded.output.diagnostics.guard_pair_count, 1);
  EXPECT_EQ(guarded.output.diagnostics.guard_violations, 1);
  EXPECT_NEAR(guarded.output.diagnostics.guard_gaps[0], gap, 1e-12);
  // The promise over the horizon: held for 2·dt (one tick late) at least (1 − k) of the gap.
  const double rate = guarded.left() - guarded.right();
  EXPECT_GE(gap + horizon * rate, 0.5 * gap);
  EXPECT_GE(gap + dt * rate, 0.75 * gap);  // on time: the concave bound halfway
  // Least squares: both arms give up the same amount, and no more than the margin needs:
  // H·ḋ ≥ 1.1·E − k·g, E = ½H²(q̇_L² + q̇_R²) of the nominal command (reach = 1 for a slider).
  EXPECT_NEAR(guarded.left() - paper.left(), -(guarded.right() - paper.right()), 1e-9);
  const double curvature = 0.5 * horizon * horizon * (paper.left() * paper.left() + paper.right() * paper.right());
  EXPECT_LE(gap + horizon * rate, 0.5 * gap + 1.1 * curvature + 1e-9);
}

// The guard's hysteresis (RuntimeOptions::guard_memory): after a tick the guard cut, the
// next commands carry the cut, fading by the memory factor per tick, even where the nominal
// command would need none; without memory the command is the nominal one at once.
TEST(RuntimeController, GuardCorrectionFadesOutOverTheNextTicks) {
  const Twist approach_left = linear(0, -1, 0), approach_right = linear(0, 1, 0);
  const Twist apart_left = linear(0, 0.2, 0), apart_right = linear(0, -0.2, 0);
  const double q_left = -0.31;  // gap 0.04
  Sliders fresh(config::ControllerMode::Guarded);
  fresh.run(q_left, 0.0, apart_left, apart_right);  // opening: nothing to guard
  ASSERT_FALSE(fresh.output.diagnostics.guard_acted);
  const double nominal_left = fresh.left(), nominal_right = fresh.right();
  for (const double memory : {0.85, 0.0}) {
    RuntimeOptions options;
    options.guard_memory = memory;
    Sliders s(test::makeSliderModel(config::ControllerMode::Guarded), options);
    s.run(q_left, 0, approach_left, approach_right);  // closing at 2 m/s: cut
    ASSERT_TRUE(s.output.diagnostics.guard_acted);
    const BothArmsVector cut = s.controller.workspace().guard_correction;
    ASSERT_EQ(cut.size(), 2);
    EXPECT_GT(cut[0], 0.1);  // the left arm was slowed (its plan is −1)
    EXPECT_LT(cut[1], -0.1);
    double carried = memory;
    for (int tick = 0; tick < 30; ++tick) {  // the same place, the plans now opening the gap
      s.run(q_left, 0, apart_left, apart_right);
      EXPECT_FALSE(s.output.diagnostics.guard_acted);
      EXPECT_NEAR(s.left(), nominal_left + carried * cut[0], 1e-12) << "memory " << memory << ", tick " << tick;
      EXPECT_NEAR(s.right(), nominal_right + carried * cut[1], 1e-12) << "memory " << memory << ", tick " << tick;
      carried *= memory;
    }
  }
}

// Both sliders driven into each other for 6 s: the sphere gap 0.35 + q_left − q_right
// (margins 0.15 in all) must settle at the guard's clearance, never below it; without a
// clearance the guard lets it close to nearly zero.
double closestGapWhenDrivenTogether(double guard_clearance) {
  config::ControlModel model = test::makeSliderModel(config::ControllerMode::Guarded);
  model.controller.guard_clearance = guard_clearance;
  Sliders s(model);
  double q_left = -0.15, q_right = 0.0, closest = 1.0;
  const double dt = 1.0 / 50;
  for (int tick = 0; tick < 300; ++tick) {
    s.run(q_left, q_right, linear(0, -1, 0), linear(0, 1, 0));  // faster than V_max can repel
    q_left += dt * s.left();
    q_right += dt * s.right();
    closest = std::min(closest, 0.35 + q_left - q_right);
  }
  return closest;
}

TEST(RuntimeController, GuardKeepsItsClearanceOnSliders) {
  const double with_clearance = closestGapWhenDrivenTogether(0.03);
  EXPECT_GE(with_clearance, 0.03 - 1e-9);
  EXPECT_LE(with_clearance, 0.03 + 0.005);  // it does not stop far before the clearance
  EXPECT_LT(closestGapWhenDrivenTogether(0.0), 0.01);
  // A slow approach (0.1 m/s each, which the repulsion turns around: the nominal command keeps
  // the promise) is guarded when its worst-case gap after the horizon, less the clearance, is
  // inside β_guard of the zone: at gap 0.06 the command opens it by H·ḋ ≈ 0.04·0.18 m, and a
  // clearance of 0.03 leaves (0.03 + 0.0073)/0.15 ≈ 0.25 < 0.3; without one, 0.45 > 0.3.
  config::ControlModel model = test::makeSliderModel(config::ControllerMode::Guarded);
  model.controller.guard_clearance = 0.03;
  Sliders s(model);
  s.run(-0.29, 0, linear(0, -0.1, 0), linear(0, 0.1, 0));
  EXPECT_EQ(s.output.diagnostics.guard_violations, 0);
  EXPECT_EQ(s.output.diagnostics.guard_pair_count, 1);
  EXPECT_NEAR(s.output.diagnostics.guard_gaps[0], 0.06, 1e-12);
  EXPECT_FALSE(s.output.diagnostics.guard_acted);  // in the zone, but nothing to correct
  Sliders plain(config::ControllerMode::Guarded);
  plain.run(-0.29, 0, linear(0, -0.1, 0), linear(0, 0.1, 0));
  EXPECT_EQ(plain.output.diagnostics.guard_pair_count, 0);
  // The same gap at 1 m/s each: the command would close 0.064 m over the horizon, so the pair
  // is guarded whatever its β (the old fixed-β rule missed exactly this).
  plain.run(-0.29, 0, linear(0, -1, 0), linear(0, 1, 0));
  EXPECT_EQ(plain.output.diagnostics.guard_violations, 1);
  EXPECT_EQ(plain.output.diagnostics.guard_pair_count, 1);
  EXPECT_TRUE(plain.output.diagnostics.guard_acted);
}

TEST(RuntimeModel, PairsWithoutIgnoredAndStaticOnes) {
  config::ControlModel source = test::makeTwoArmModel(10);
  source.controller.intra_arm_pairs = true;
  const ControllerModel full(source);
  EXPECT_EQ(full.pairCount(PairKind::Cross), 100);
  EXPECT_EQ(full.pairCount(PairKind::Body), 20);
  EXPECT_GT(full.pairCount(PairKind::IntraArm), 0);
  EXPECT_EQ(full.pairCount(), full.pairCount(PairKind::Cross) + full.pairCount(PairKind::Body) +
                                  full.pairCount(PairKind::IntraArm));
  std::set<std::tuple<int, int, int, int>> seen;
  for (const PairBlock& block : full.blocks())
    for (int p = block.begin; p < block.end; ++p) {
      const SpherePair& pair = full.pairs()[static_cast<size_t>(p)].pair;
      EXPECT_TRUE(seen.insert({pair.arm_a, pair.sphere_a, pair.arm_b, pair.sphere_b}).second) << "pair twice";
      const ModelSphere& a = full.arm(pair.arm_a).spheres[static_cast<size_t>(pair.sphere_a)];
      EXPECT_EQ(a.group, block.group_a);
      if (block.kind == PairKind::IntraArm) {
        const ModelSphere& b = full.arm(pair.arm_b).spheres[static_cast<size_t>(pair.sphere_b)];
        EXPECT_EQ(pair.arm_a, pair.arm_b);
        EXPECT_GE(std::abs(a.frame - b.frame), 2) << a.link << " " << b.link;
        EXPECT_EQ(b.group, block.group_b);
      } else if (block.kind == PairKind::Cross) {
        EXPECT_EQ(pair.arm_a, kLeft);
        EXPECT_EQ(pair.arm_b, kRight);
      } else {
        EXPECT_EQ(pair.arm_b, kBodyArm);
        EXPECT_EQ(full.body()[static_cast<size_t>(pair.sphere_b)].group, block.group_b);
      }
    }

  // Paper mode is the paper: its B matrix is left × right only, unless body pairs are asked for.
  config::ControlModel paper_source = test::makeTwoArmModel(10, config::ControllerMode::Paper);
  EXPECT_EQ(ControllerModel(paper_source).pairCount(PairKind::Body), 0);
  paper_source.controller.body_pairs = true;
  EXPECT_EQ(ControllerModel(paper_source).pairCount(PairKind::Body), 20);
  config::ControlModel guarded_without = test::makeTwoArmModel(10);
  guarded_without.controller.body_pairs = false;
  EXPECT_EQ(ControllerModel(guarded_without).pairCount(PairKind::Body), 0);

  source.ignored_pairs.push_back({"right_link2", "left_link2", "never"});
  const ControllerModel ignored(source);
  int left_on_2 = 0;
  for (const auto& sphere : ignored.arm(kLeft).spheres) left_on_2 += sphere.link == "left_link2";
  ASSERT_GT(left_on_2, 0);
  EXPECT_EQ(ignored.pairCount(PairKind::Cross), 100 - left_on_2 * left_on_2);
  for (const EvaluatedPair& pair : ignored.pairs()) {
    if (pair.pair.arm_b != kRight || pair.pair.arm_a != kLeft) continue;
    EXPECT_FALSE(ignored.arm(kLeft).spheres[static_cast<size_t>(pair.pair.sphere_a)].link == "left_link2" &&
                 ignored.arm(kRight).spheres[static_cast<size_t>(pair.pair.sphere_b)].link == "right_link2");
  }

  config::ControlModel swapped = test::makeTwoArmModel(4);
  std::swap(swapped.arms[0], swapped.arms[1]);
  EXPECT_EQ(ControllerModel(swapped).arm(kLeft).name, "left");
}

TEST(RuntimeModel, RejectsModelsItCannotDrive) {
  config::ControlModel no_arm = test::makeTwoArmModel(4);
  no_arm.arms.clear();
  try {
    ControllerModel model(no_arm);
    FAIL() << "a model without arms accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::ControlYaml);
  }
  config::ControlModel bad_frame = test::makeTwoArmModel(4);
  bad_frame.arms[0].spheres[0].frame = 8;
  EXPECT_THROW(ControllerModel{bad_frame}, Error);
  config::ControlModel zero_margins = test::makeSliderModel();
  zero_margins.arms[0].spheres[0].margin = 0;
  zero_margins.arms[1].spheres[0].margin = 0;
  EXPECT_THROW(ControllerModel{zero_margins}, Error);
}

// Jacobians of the chain (used for J_c and J_e) against central finite differences.
TEST(RuntimeKinematics, JacobiansMatchFiniteDifferences) {
  const ControllerModel model(test::makeTwoArmModel(10));
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const ModelArm& arm = model.arm(trial % 2);
    const JointVector q = test::randomConfiguration(arm, rng);
    kin::ChainPose pose(arm.chain.dof());
    arm.chain.forward(q, pose);
    const double h = 1e-6;
    for (int s = 0; s < static_cast<int>(arm.spheres.size()); ++s) {
      const int frame = arm.spheres[static_cast<size_t>(s)].frame;
      Eigen::MatrixXd jacobian(3, frame);
      arm.chain.pointJacobian(pose, frame, test::sphereCenter(arm, q, s), jacobian);
      for (int k = 0; k < 7; ++k) {
        JointVector plus = q, minus = q;
        plus[k] += h;
        minus[k] -= h;
        const Eigen::Vector3d numeric = (test::sphereCenter(arm, plus, s) - test::sphereCenter(arm, minus, s)) / (2 * h);
        const Eigen::Vector3d analytic = k < frame ? Eigen::Vector3d(jacobian.col(k)) : Eigen::Vector3d::Zero();
        EXPECT_NEAR((numeric - analytic).norm(), 0.0, 1e-8) << "sphere " << s << " joint " << k;
      }
    }
    Eigen::MatrixXd tip(6, 7);
    arm.chain.tipJacobian(pose, tip);
    for (int k = 0; k < 7; ++k) {
      JointVector plus = q, minus = q;
      plus[k] += h;
      minus[k] -= h;
      kin::ChainPose pose_plus(7), pose_minus(7);
      arm.chain.forward(plus, pose_plus);
      arm.chain.forward(minus, pose_minus);
      const Eigen::Vector3d linear_rate = (pose_plus.tip.translation() - pose_minus.tip.translation()) / (2 * h);
      const Eigen::AngleAxisd turn(pose_plus.tip.linear() * pose_minus.tip.linear().transpose());
      const Eigen::Vector3d angular_rate = turn.axis() * turn.angle() / (2 * h);
      EXPECT_NEAR((linear_rate - tip.col(k).head<3>()).norm(), 0.0, 1e-8);
      EXPECT_NEAR((angular_rate - tip.col(k).tail<3>()).norm(), 0.0, 1e-7);
    }
  }
}

// Finds a configuration of the synthetic robot whose closest pair is in the repulsion zone
// on proximal links (so that the distal-joint rule is visible).
struct NearConfiguration {
  std::array<JointVector, 2> q;
  SpherePair pair;
};
NearConfiguration findNearConfiguration(const ControllerModel& model, std::mt19937_64& rng, int max_frame) {
  Controller controller(model);
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  for (int attempt = 0; attempt < 200000; ++attempt) {
    for (int a = 0; a < 2; ++a) input.arms[static_cast<size_t>(a)].q = test::randomConfiguration(model.arm(a), rng);
    controller.update(input, output);
    const SpherePair pair = output.diagnostics.pair;
    const double beta = output.diagnostics.beta_min;
    if (pair.arm_b != kRight || !(beta > 0.1 && beta < 0.9)) continue;
    // Frame 1 spheres sit on the roll axis of joint 1: no joint before them can move them.
    const int frame_a = model.arm(kLeft).spheres[static_cast<size_t>(pair.sphere_a)].frame;
    const int frame_b = model.arm(kRight).spheres[static_cast<size_t>(pair.sphere_b)].frame;
    if (frame_a >= 2 && frame_a <= max_frame && frame_b >= 2 && frame_b <= max_frame)
      return {{input.arms[0].q, input.arms[1].q}, pair};
  }
  ADD_FAILURE() << "no near configuration found";
  return {};
}

TEST(RuntimeController, RepulsionMovesControlPointsApartWithDistalJointsZero) {
  const ControllerModel model(test::makeTwoArmModel(10, config::ControllerMode::Paper));
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const NearConfiguration near = findNearConfiguration(model, rng, 5);
    Controller controller(model);
    Input input = controller.makeInput();
    Output output = controller.makeOutput();
    input.arms[kLeft].q = near.q[0];
    input.arms[kRight].q = near.q[1];
    EXPECT_EQ(controller.update(input, output), Status::Repulsing);
    const Eigen::Vector3d p_left = test::sphereCenter(model.arm(kLeft), near.q[0], near.pair.sphere_a);
    const Eigen::Vector3d p_right = test::sphereCenter(model.arm(kRight), near.q[1], near.pair.sphere_b);
    const Eigen::Vector3d u = (p_left - p_right).normalized();
    for (int a = 0; a < 2; ++a) {
      const int sphere = a == kLeft ? near.pair.sphere_a : near.pair.sphere_b;
      const int frame = model.arm(a).spheres[static_cast<size_t>(sphere)].frame;
      const JointVector& rep = controller.workspace().arms[static_cast<size_t>(a)].qdot_repulsion;
      for (int k = frame; k < 7; ++k) EXPECT_EQ(rep[k], 0.0) << "distal joint " << k;
      // Velocity of the control point under q̇_rep, by finite differences of the FK.
      const double h = 1e-6;
      const JointVector moved = near.q[static_cast<size_t>(a)] + h * rep;
      const Eigen::Vector3d velocity = (test::sphereCenter(model.arm(a), moved, sphere) -
                                        test::sphereCenter(model.arm(a), near.q[static_cast<size_t>(a)], sphere)) /
                                       h;
      const double along = velocity.dot(u);
      if (a == kLeft) {
        EXPECT_GT(along, 0.0) << "left control point not pushed away from the right one";
      } else {
        EXPECT_LT(along, 0.0) << "right control point not pushed away from the left one";
      }
      // Damped LS: close to the requested v (not more), mostly along ±u.
      EXPECT_LE(velocity.norm(), output.diagnostics.repulsive_speed * (1 + 1e-6));
      EXPECT_GT(std::abs(along), 0.5 * velocity.norm());
    }
  }
}

TEST(RuntimeController, VelocityLimitKeepsDirectionOnSevenDof) {
  const ControllerModel model(test::makeTwoArmModel(10, config::ControllerMode::Paper));
  Controller controller(model);
  Input input = controller.makeInput();
  Output slow = controller.makeOutput(), fast = controller.makeOutput();
  input.arms[kLeft].q << 0.1, -0.5, -0.2, 0.9, 0.3, -0.6, 0.0;
  input.arms[kRight].q << -0.1, 0.5, 0.2, -0.9, -0.3, 0.6, 0.0;
  Twist plan;
  plan << 0.05, 0.02, -0.03, 0.1, 0.0, 0.05;
  input.arms[kLeft].twist = plan;
  controller.update(input, slow);
  ASSERT_EQ(slow.status, Status::Ok);
  input.arms[kLeft].twist = 100 * plan;
  controller.update(input, fast);
  const JointVector& qs = slow.qdot[kLeft];
  const JointVector& qf = fast.qdot[kLeft];
  EXPECT_NEAR(qf.cwiseAbs().maxCoeff(), 2.0, 1e-12);  // one joint exactly at its limit
  EXPECT_NEAR(qf.normalized().dot(qs.normalized()), 1.0, 1e-12);
  EXPECT_LT(fast.diagnostics.arms[kLeft].velocity_scale, 1.0);
}

TEST(RuntimeController, JointAtItsLimitIsHeldAndTheOthersKeepTheToolOnItsPath) {
  const ControllerModel model(test::makeTwoArmModel(10, config::ControllerMode::Paper));
  Controller controller(model);
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  input.arms[kLeft].q << 0.1, -0.5, -0.2, 2.0, 0.3, -0.6, 0.0;  // joint 4 at its upper limit
  input.arms[kRight].q << -0.1, 0.5, 0.2, -0.9, -0.3, 0.6, 0.0;
  const Eigen::MatrixXd jacobian = test::tipJacobianAt(model.arm(kLeft), input.arms[kLeft].q);
  // A plan the unconstrained solution answers mostly with joint 4, further up.
  Eigen::VectorXd wanted = Eigen::VectorXd::Zero(7);
  wanted << 0.1, 0.0, 0.1, 0.8, 0.0, 0.1, 0.0;
  Twist plan = jacobian * wanted;
  plan.tail<3>().setZero();
  input.arms[kLeft].twist = plan;
  controller.update(input, output);
  ASSERT_EQ(output.status, Status::Ok);
  const JointVector& qdot = output.qdot[kLeft];
  EXPECT_LE(qdot[3], 1e-15);  // it may not pass the limit
  // Clamping the damped solution instead: the tool's twist error is what the held joint took.
  const Eigen::MatrixXd gram = jacobian * jacobian.transpose() + 0.0025 * Eigen::MatrixXd::Identity(6, 6);
  Eigen::VectorXd clamped = jacobian.transpose() * gram.inverse() * plan;
  ASSERT_GT(clamped[3], 0.1);  // the full solution does drive joint 4 up
  clamped[3] = 0.0;
  const double clamped_error = (jacobian * clamped - plan).norm();
  const double held_error = (jacobian * qdot - plan).norm();
  EXPECT_LT(held_error, 0.5 * clamped_error) << "held " << held_error << ", clamped " << clamped_error;
}

}  // namespace
}  // namespace sg::runtime
