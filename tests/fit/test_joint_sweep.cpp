// The spheres of a link on a prismatic joint outside the arms cover its whole travel
// (fit/joint_sweep.h): checked against the swept spheres themselves, point by point.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "sphereguard/fit/joint_sweep.h"

namespace sg::fit {
namespace {

TEST(JointSweep, CopiesAndGrowthAsSpecified) {
  // r = 2 cm over 4 cm of travel: growth a quarter of the radius (5 mm) needs a spacing of
  // 1 cm, so 5 copies at q = 0, 1, 2, 3, 4 cm.
  const JointSweep sweep = sweepAlongPrismaticJoint({{Eigen::Vector3d(0.1, 0, 0), 0.02}}, Eigen::Vector3d::UnitY(), 0, 0.04);
  ASSERT_EQ(sweep.copies, 5);
  EXPECT_NEAR(sweep.growth, 0.005, 1e-12);
  ASSERT_EQ(sweep.spheres.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(sweep.spheres[static_cast<size_t>(k)].center.y(), 0.01 * k, 1e-12);
    EXPECT_NEAR(sweep.spheres[static_cast<size_t>(k)].radius, 0.025, 1e-12);
  }
}

TEST(JointSweep, EveryPointOfTheSweptSpheresIsCovered) {
  const std::vector<Sphere> fitted{{Eigen::Vector3d(0, 0, 0.01), 0.012}, {Eigen::Vector3d(0.005, 0, 0.04), 0.008}};
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 0).normalized();
  const double lower = -0.01, upper = 0.05;
  const JointSweep sweep = sweepAlongPrismaticJoint(fitted, axis, lower, upper);
  EXPECT_LE(sweep.copies, 9);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<double> normal(0, 1);
  double worst = -1;  // largest (distance to the nearest covering surface) over points
  for (int i = 0; i < 20000; ++i) {
    const Sphere& s = fitted[static_cast<size_t>(i % 2)];
    const double q = lower + (upper - lower) * unit(rng);
    Eigen::Vector3d d(normal(rng), normal(rng), normal(rng));
    const Eigen::Vector3d point = s.center + q * axis + s.radius * d.normalized();  // on the sphere at q
    double inside = std::numeric_limits<double>::infinity();
    for (const auto& c : sweep.spheres) inside = std::min(inside, (point - c.center).norm() - c.radius);
    worst = std::max(worst, inside);
  }
  EXPECT_LE(worst, 1e-12);
  // Without the growth the copies alone would not do it (the test can fail).
  std::vector<Sphere> bare = sweep.spheres;
  for (auto& s : bare) s.radius -= sweep.growth;
  const Eigen::Vector3d between = fitted[0].center + (lower + 0.5 * (upper - lower) / (sweep.copies - 1)) * axis +
                                  fitted[0].radius * Eigen::Vector3d::UnitZ().cross(axis).normalized();
  double gap = std::numeric_limits<double>::infinity();
  for (const auto& c : bare) gap = std::min(gap, (between - c.center).norm() - c.radius);
  EXPECT_GT(gap, 0);
}

TEST(JointSweep, NoTravelLeavesTheSpheres) {
  const std::vector<Sphere> fitted{{Eigen::Vector3d(1, 2, 3), 0.1}};
  const JointSweep sweep = sweepAlongPrismaticJoint(fitted, Eigen::Vector3d::UnitX(), 0.2, 0.2);
  ASSERT_EQ(sweep.spheres.size(), 1u);
  EXPECT_EQ(sweep.spheres[0].center, fitted[0].center);
  EXPECT_EQ(sweep.spheres[0].radius, 0.1);
}

}  // namespace
}  // namespace sg::fit
