// ControllerModel::fromYaml: a model written as control-point YAML and read back drives
// the controller exactly like the model built in code.
#include <gtest/gtest.h>

#include <random>

#include "sphereguard/common/error.h"
#include "sphereguard/config/control_document.h"
#include "sphereguard/config/control_yaml.h"
#include "sphereguard/runtime/controller.h"
#include "runtime/test_models.h"
#include "support/test_support.h"

namespace sg::runtime {
namespace {

TEST(RuntimeYaml, ModelFromYamlMatchesModelInCode) {
  test::TempDir dir;
  config::ControlDocument source{test::makeTwoArmModel(10)};  // a file of the model alone
  source.controller.beta_guard = 0.35;
  source.controller.rate_hz = 100;
  test::setAccelerationLimits(source, 6.5);
  const auto path = dir.path() / "two_arm.yaml";
  config::writeControlYaml(path, source);
  const ControllerModel from_yaml = ControllerModel::fromYaml(path);
  const ControllerModel in_code(source);
  EXPECT_EQ(from_yaml.parameters().beta_guard, 0.35);
  EXPECT_EQ(from_yaml.dt(), 0.01);
  EXPECT_EQ(from_yaml.pairCount(), in_code.pairCount());
  EXPECT_EQ(from_yaml.arm(kLeft).spheres.size(), 10u);
  EXPECT_EQ(from_yaml.arm(kRight).max_acceleration[3], 6.5);

  Controller a(from_yaml), b(in_code);
  Input input = a.makeInput();
  Output out_a = a.makeOutput(), out_b = b.makeOutput();
  std::mt19937_64 rng(5);
  int repulsing = 0;
  for (int n = 0; n < 2000; ++n) {
    for (int arm = 0; arm < 2; ++arm) {
      input.arms[static_cast<size_t>(arm)].q = test::randomConfiguration(in_code.arm(arm), rng);
      input.arms[static_cast<size_t>(arm)].twist.setConstant(0.1);
    }
    a.update(input, out_a);
    b.update(input, out_b);
    ASSERT_EQ(out_a.status, out_b.status);
    repulsing += out_a.status == Status::Repulsing;
    for (int arm = 0; arm < 2; ++arm)
      EXPECT_NEAR((out_a.qdot[static_cast<size_t>(arm)] - out_b.qdot[static_cast<size_t>(arm)]).norm(), 0.0, 1e-12);
  }
  EXPECT_GT(repulsing, 10);
}

TEST(RuntimeYaml, MissingFileIsAnError) {
  test::TempDir dir;
  EXPECT_THROW(ControllerModel::fromYaml(dir.path() / "absent.yaml"), Error);
}

}  // namespace
}  // namespace sg::runtime
