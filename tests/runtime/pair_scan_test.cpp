// The broad phase against brute force: segment distances on analytic cases, every capsule
// and bounding-sphere bound below the true gaps, and the closest-pair search equal to a scan
// of every pair (β, pair, the near list, the left/right and elbow minima) on random postures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sphereguard/runtime/controller.h"
#include "sphereguard/runtime/pair_scan.h"
#include "sphereguard/runtime/segment_distance.h"
#include "runtime/test_models.h"

namespace sg::runtime {
namespace {

using Eigen::Vector3d;

TEST(SegmentDistance, PointAgainstSegmentOnAnalyticCases) {
  const Vector3d a(0, 0, 0), b(2, 0, 0);
  EXPECT_DOUBLE_EQ(pointSegmentDistance2(Vector3d(1, 3, 0), a, b), 9.0);   // above the middle
  EXPECT_DOUBLE_EQ(pointSegmentDistance2(Vector3d(-3, 4, 0), a, b), 25.0);  // beyond a: to a
  EXPECT_DOUBLE_EQ(pointSegmentDistance2(Vector3d(5, 0, 4), a, b), 25.0);   // beyond b: to b
  EXPECT_DOUBLE_EQ(pointSegmentDistance2(Vector3d(0.5, 0, 0), a, b), 0.0);  // on it
  EXPECT_DOUBLE_EQ(pointSegmentDistance2(Vector3d(1, 1, 1), a, a), 3.0);    // a point
}

TEST(SegmentDistance, SegmentAgainstSegmentOnAnalyticCases) {
  // Skew, closest points inside both: x-axis segment and a y-parallel one 2 above.
  EXPECT_DOUBLE_EQ(segmentSegmentDistance2(Vector3d(-1, 0, 0), Vector3d(1, 0, 0), Vector3d(0, -1, 2), Vector3d(0, 1, 2)),
                   4.0);
  // Crossing: 0.
  EXPECT_NEAR(segmentSegmentDistance2(Vector3d(-1, 0, 0), Vector3d(1, 0, 0), Vector3d(0, -1, 0), Vector3d(0, 1, 0)), 0.0,
              1e-30);
  // Parallel, overlapping along x, 3 apart.
  EXPECT_DOUBLE_EQ(segmentSegmentDistance2(Vector3d(0, 0, 0), Vector3d(4, 0, 0), Vector3d(1, 3, 0), Vector3d(6, 3, 0)),
                   9.0);
  // Parallel and disjoint along x: end to end, 1 in x and 1 in y.
  EXPECT_DOUBLE_EQ(segmentSegmentDistance2(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(2, 1, 0), Vector3d(3, 1, 0)),
                   2.0);
  // Collinear, a gap of 1.
  EXPECT_DOUBLE_EQ(segmentSegmentDistance2(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(2, 0, 0), Vector3d(5, 0, 0)),
                   1.0);
  // Clamped on both: the closest points are two ends.
  EXPECT_DOUBLE_EQ(segmentSegmentDistance2(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(3, 1, 0), Vector3d(3, 5, 0)),
                   5.0);
  // Degenerate: point/segment and point/point.
  EXPECT_DOUBLE_EQ(segmentSegmentDistance2(Vector3d(1, 2, 0), Vector3d(1, 2, 0), Vector3d(0, 0, 0), Vector3d(2, 0, 0)),
                   4.0);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance2(Vector3d(0, 0, 0), Vector3d(2, 0, 0), Vector3d(1, 0, 3), Vector3d(1, 0, 3)),
                   9.0);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance2(Vector3d(1, 1, 1), Vector3d(1, 1, 1), Vector3d(0, 0, 0), Vector3d(0, 0, 0)),
                   3.0);
}

TEST(SegmentDistance, NoSampledPairOfPointsIsCloser) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  auto point = [&] { return Vector3d(uniform(rng), uniform(rng), uniform(rng)); };
  for (int trial = 0; trial < 2000; ++trial) {
    const Vector3d p0 = point(), p1 = trial % 7 == 0 ? p0 : point(), q0 = point();
    const Vector3d q1 = trial % 5 == 0 ? q0 + 1e-3 * (p1 - p0) : point();  // near-parallel now and then
    const double computed = segmentSegmentDistance2(p0, p1, q0, q1);
    double sampled = 1e300;
    for (int i = 0; i <= 100; ++i)
      sampled = std::min(sampled, pointSegmentDistance2(p0 + (i / 100.0) * (p1 - p0), q0, q1));
    ASSERT_LE(computed, sampled + 1e-12) << "trial " << trial;
    ASSERT_GE(computed, sampled - 2e-4) << "trial " << trial;  // the samples are 1/100 apart
  }
}

// The pairs' β from the centers alone, ordered by (β, index).
struct Ranked {
  double beta;
  int index;
  bool operator<(const Ranked& other) const { return beta < other.beta || (beta == other.beta && index < other.index); }
};

double bruteBeta(const ControllerModel& model, const Workspace& workspace, int index) {
  return pairBeta(model, workspace, model.pairs()[static_cast<size_t>(index)]);
}

bool movable(const ControllerModel& model, int arm, int sphere) {
  const int frame = model.arm(arm).spheres[static_cast<size_t>(sphere)].frame;
  return frame > 0 && frame < model.dof(arm);
}

// Runs the search on `trials` random postures, close ones preferred, against every pair.
void expectSearchMatchesBruteForce(const config::ControlModel& source, int trials, uint64_t seed) {
  const ControllerModel model(source);
  Workspace workspace(model);
  Controller controller(model);
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  std::mt19937_64 rng(seed);
  int repulsing = 0;
  for (int trial = 0; trial < trials; ++trial) {
    for (int a = 0; a < model.armCount(); ++a)
      input.arms[static_cast<size_t>(a)].q = test::randomConfiguration(model.arm(a), rng);
    workspace.reset();
    update(model, workspace, input, output);  // kinematics, centers and the groups' capsules
    const ClosestPair closest = findClosestPair(model, workspace);

    std::vector<Ranked> all, cross;
    std::array<Ranked, kArmCount> elbow{Ranked{1e300, -1}, Ranked{1e300, -1}};
    for (int p = 0; p < model.pairCount(); ++p) {
      const Ranked ranked{bruteBeta(model, workspace, p), p};
      all.push_back(ranked);
      const SpherePair& pair = model.pairs()[static_cast<size_t>(p)].pair;
      const bool is_cross = pair.arm_a == kLeft && pair.arm_b == kRight;
      if (is_cross) cross.push_back(ranked);
      if (is_cross && movable(model, kLeft, pair.sphere_a)) elbow[kLeft] = std::min(elbow[kLeft], ranked);
      if (is_cross && movable(model, kRight, pair.sphere_b)) elbow[kRight] = std::min(elbow[kRight], ranked);
    }
    std::sort(all.begin(), all.end());
    std::sort(cross.begin(), cross.end());
    ASSERT_FALSE(all.empty());
    // Every block's bound is below each of its pairs' β (both the sphere and capsule bounds).
    for (int b = 0; b < static_cast<int>(model.blocks().size()); ++b)
      for (int p = model.blocks()[static_cast<size_t>(b)].begin; p < model.blocks()[static_cast<size_t>(b)].end; ++p)
        ASSERT_LE(blockBetaBound(model, workspace, b, 1e300), bruteBeta(model, workspace, p) + 1e-12)
            << "trial " << trial << " pair " << p;

    ASSERT_LE(closest.beta, all.front().beta + 1e-12) << "trial " << trial;  // a lower bound, to rounding
    if (all.front().beta < 1.0) {
      ++repulsing;
      ASSERT_EQ(closest.beta, all.front().beta) << "trial " << trial;
      ASSERT_EQ(closest.pair, model.pairs()[static_cast<size_t>(all.front().index)].pair) << "trial " << trial;
    }
    int expected_near = 0;
    for (const Ranked& ranked : all)
      if (ranked.beta < 1.0 && expected_near < ClosestPair::kNearPairs) {
        ASSERT_EQ(closest.near_beta[static_cast<size_t>(expected_near)], ranked.beta) << "trial " << trial;
        ASSERT_EQ(closest.near[static_cast<size_t>(expected_near)], model.pairs()[static_cast<size_t>(ranked.index)].pair);
        ++expected_near;
      }
    ASSERT_EQ(closest.near_count, expected_near) << "trial " << trial;
    if (!cross.empty()) {
      ASSERT_LE(closest.cross_beta, cross.front().beta + 1e-12);
      if (cross.front().beta < 1.0) {
        ASSERT_EQ(closest.cross_beta, cross.front().beta) << "trial " << trial;
        ASSERT_EQ(closest.cross_pair, model.pairs()[static_cast<size_t>(cross.front().index)].pair);
      }
    }
    if (model.parameters().nullspace)
      for (int a = 0; a < kArmCount; ++a)
        if (elbow[static_cast<size_t>(a)].beta < 1.0) {
          ASSERT_EQ(closest.elbow_beta[static_cast<size_t>(a)], elbow[static_cast<size_t>(a)].beta) << "trial " << trial;
          ASSERT_EQ(closest.elbow_pair[static_cast<size_t>(a)],
                    model.pairs()[static_cast<size_t>(elbow[static_cast<size_t>(a)].index)].pair);
        }
  }
  // The postures must exercise the search where it matters.
  EXPECT_GT(repulsing, trials / 20) << "too few postures with a pair in a repulsion zone";
}

TEST(ClosestPairSearch, MatchesEveryPairOnTheCoarseModel) {
  expectSearchMatchesBruteForce(test::makeTwoArmModel(10), 4000, 1);
}

TEST(ClosestPairSearch, MatchesEveryPairOnTheFineModelWithNullSpaceAndIntraArmPairs) {
  config::ControlModel source = test::makeTwoArmModel(64);
  source.controller.nullspace = true;
  source.controller.intra_arm_pairs = true;
  expectSearchMatchesBruteForce(source, 1500, 2);
}

TEST(ClosestPairSearch, MatchesEveryPairInPaperMode) {
  expectSearchMatchesBruteForce(test::makeTwoArmModel(24, config::ControllerMode::Paper), 2000, 3);
}

}  // namespace
}  // namespace sg::runtime
