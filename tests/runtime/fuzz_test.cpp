// A million random inputs — positions anywhere (also singular postures and beyond the
// limits), twists up to 10× what the arms can do, some NaN/inf — must give finite commands
// within the velocity limits, and zero for invalid inputs.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "sphereguard/runtime/controller.h"
#include "runtime/test_models.h"

namespace sg::runtime {
namespace {

TEST(RuntimeFuzz, MillionRandomInputsGiveBoundedFiniteCommands) {
  config::ControlModel source = test::makeTwoArmModel(10);
  source.controller.intra_arm_pairs = true;
  Controller guarded{ControllerModel(source)};
  source.controller.mode = config::ControllerMode::Paper;
  source.controller.nullspace = true;
  source.controller.all_active_pairs = true;
  Controller paper{ControllerModel(source)};
  Input input = guarded.makeInput();
  Output output = guarded.makeOutput();
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 99);
  const double specials[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), 1e300};
  // One count per Status value (InvalidInput is the last one).
  std::array<long, static_cast<size_t>(Status::InvalidInput) + 1> statuses{};
  const int total = 1000000;
  for (int n = 0; n < total; ++n) {
    Controller& controller = n % 2 == 0 ? guarded : paper;
    for (int a = 0; a < kArmCount; ++a) {
      const ModelArm& arm = controller.model().arm(a);
      ArmInput& arm_input = input.arms[static_cast<size_t>(a)];
      const int kind = pick(rng);
      for (int k = 0; k < 7; ++k) {
        if (kind < 5)
          arm_input.q[k] = 1.2 * arm.upper[k] * unit(rng);  // partly beyond the limits
        else if (kind < 15)
          arm_input.q[k] = (k % 2 == 1) ? 0.0 : arm.upper[k] * unit(rng);  // stretched: singular
        else
          arm_input.q[k] = arm.upper[k] * unit(rng);
      }
      for (int c = 0; c < 3; ++c) arm_input.twist[c] = 10.0 * unit(rng);
      for (int c = 3; c < 6; ++c) arm_input.twist[c] = 20.0 * unit(rng);
      if (kind == 99) arm_input.q[pick(rng) % 7] = specials[pick(rng) % 4];
      if (kind == 98) arm_input.twist[pick(rng) % 6] = specials[pick(rng) % 4];
      if (kind == 97) arm_input.twist.setZero();
    }
    const Status status = controller.update(input, output);
    ++statuses.at(static_cast<size_t>(status));
    for (int a = 0; a < kArmCount; ++a) {
      const JointVector& qdot = output.qdot[static_cast<size_t>(a)];
      ASSERT_EQ(qdot.size(), 7);
      ASSERT_TRUE(qdot.allFinite()) << "tick " << n;
      ASSERT_LE((qdot.cwiseAbs() - controller.model().arm(a).max_velocity).maxCoeff(), 1e-12) << "tick " << n;
      if (status == Status::InvalidInput) {
        ASSERT_EQ(qdot.norm(), 0.0);
      }
    }
  }
  auto count = [&](Status s) { return statuses[static_cast<size_t>(s)]; };
  std::printf("fuzz: ok %ld, repulsing %ld, yielding %ld, stopped %ld, predicted collision %ld, invalid %ld\n",
              count(Status::Ok), count(Status::Repulsing), count(Status::Yielding), count(Status::Stopped),
              count(Status::PredictedCollision), count(Status::InvalidInput));
  // Every status but Stopped (which needs a guard left with no safe motion) and Yielding
  // (which needs consecutive ticks of a real motion) must have occurred.
  EXPECT_GT(statuses[static_cast<int>(Status::Ok)], 0);
  EXPECT_GT(statuses[static_cast<int>(Status::Repulsing)], 0);
  EXPECT_GT(statuses[static_cast<int>(Status::PredictedCollision)], 0);
  EXPECT_GT(statuses[static_cast<int>(Status::InvalidInput)], 0);
}

}  // namespace
}  // namespace sg::runtime
