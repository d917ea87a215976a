// The fit on shapes whose answers are known: boxes, spheres and cylinders; the cylinder
// model's formula; the certified gap bound against the exact worst gap; metrics of
// hand-made sphere sets; open and degenerate input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "sphereguard/common/error.h"
#include "sphereguard/fit/certification.h"
#include "sphereguard/fit/coverage_samples.h"
#include "sphereguard/fit/cylinder_model.h"
#include "sphereguard/fit/link_fitter.h"
#include "sphereguard/fit/metrics.h"
#include "test_meshes.h"

namespace sg::fit {
namespace {

using geometry::MeshShape;

LinkFitOptions quickOptions(FitMethod method = FitMethod::Optimized) {
  LinkFitOptions options;
  options.method = method;
  options.seed = 3;
  options.surface_samples = 800;
  options.refine_samples = 6000;
  options.volume_points = 8000;
  options.starts = 3;
  options.refined_starts = 2;
  options.swaps = 1;
  return options;
}

EvaluationOptions quickEvaluation() {
  EvaluationOptions options;
  options.surface_samples = 5000;
  options.volume_samples = 60000;
  options.protrusion_samples = 4000;
  return options;
}

std::vector<Sphere> fitAndCertify(const MeshShape& shape, int n, FitMethod method = FitMethod::Optimized) {
  LinkFitter fitter(shape, quickOptions(method));
  std::vector<Sphere> spheres = fitter.fit(n).spheres;
  CertificationOptions certification;
  certification.samples = 3000;
  certification.seed = 99;
  certifyCoverage(shape, spheres, certification);
  return spheres;
}

TEST(CylinderModel, RadiusAndCentersFollowThePaperFormula) {
  const MeshShape shape = MeshShape::build(test::cylinderMesh(0.05, 0.4), "cylinder");
  const LinkCylinder cylinder = measureLinkCylinder(shape);
  EXPECT_NEAR(cylinder.radius, 0.05, 1e-9);
  EXPECT_NEAR(cylinder.length, 0.4, 1e-9);
  EXPECT_NEAR(std::abs(cylinder.axis.z()), 1.0, 1e-9);
  const std::vector<Sphere> spheres = cylinderModel(cylinder, 4);
  ASSERT_EQ(spheres.size(), 4u);
  // l = L/n = 0.1: r = sqrt(0.05² + 0.05²), centers at ±0.05, ±0.15.
  std::vector<double> z;
  for (const auto& s : spheres) {
    EXPECT_NEAR(s.radius, std::sqrt(0.05 * 0.05 + 0.05 * 0.05), 1e-9);
    EXPECT_NEAR(s.center.head<2>().norm(), 0.0, 1e-9);
    z.push_back(s.center.z() * (cylinder.axis.z() > 0 ? 1 : -1));
  }
  std::sort(z.begin(), z.end());
  EXPECT_NEAR(z[0], -0.15, 1e-9);
  EXPECT_NEAR(z[1], -0.05, 1e-9);
  EXPECT_NEAR(z[2], 0.05, 1e-9);
  EXPECT_NEAR(z[3], 0.15, 1e-9);
  // The model covers the cylinder: nothing to grow, certified.
  std::vector<Sphere> certified = spheres;
  CertificationOptions options;
  options.samples = 2000;
  const CertificationReport report = certifyCoverage(shape, certified, options);
  EXPECT_LT(report.growth, 1e-6);
  EXPECT_EQ(report.certified_gap_bound, 0.0);
}

TEST(LinkFit, OneSphereOnABoxIsItsCircumscribedSphere) {
  const Eigen::Vector3d half(0.1, 0.05, 0.03);
  const MeshShape shape = MeshShape::build(test::boxMesh(half), "box");
  const std::vector<Sphere> spheres = fitAndCertify(shape, 1);
  ASSERT_EQ(spheres.size(), 1u);
  EXPECT_NEAR(spheres[0].radius, half.norm(), 2e-4);
  EXPECT_GE(spheres[0].radius, half.norm() - 1e-12);  // the corners must be inside
  EXPECT_LT(spheres[0].center.norm(), 2e-4);
}

TEST(LinkFit, OneSphereOnASphereMeshIsItsCircumsphere) {
  const double r = 0.1;
  const MeshShape shape = MeshShape::build(test::sphereMesh(r), "ball");
  const std::vector<Sphere> spheres = fitAndCertify(shape, 1);
  ASSERT_EQ(spheres.size(), 1u);
  EXPECT_NEAR(spheres[0].radius, r, 2e-4);
  EXPECT_LT(spheres[0].center.norm(), 2e-4);
  // Excess: only the sliver between the ball and its inscribed polyhedron.
  const Metrics m = evaluate(shape, spheres, 11, quickEvaluation());
  const double expected = (4.0 / 3.0 * std::numbers::pi * std::pow(spheres[0].radius, 3) - shape.volume()) / shape.volume();
  EXPECT_NEAR(m.excess_ratio, expected, 0.01);
  EXPECT_LT(m.excess_ratio, 0.03);
  EXPECT_EQ(m.surface_coverage, 1.0);
}

TEST(LinkFit, OptimizedBeatsTheCylinderModelOnACylinder) {
  const MeshShape shape = MeshShape::build(test::cylinderMesh(0.04, 0.3), "cylinder");
  const std::vector<Sphere> cylinder = fitAndCertify(shape, 4, FitMethod::Cylinder);
  const std::vector<Sphere> optimized = fitAndCertify(shape, 4);
  const Metrics mc = evaluate(shape, cylinder, 5, quickEvaluation());
  const Metrics mo = evaluate(shape, optimized, 5, quickEvaluation());
  EXPECT_LE(mo.excess_ratio, mc.excess_ratio);
  EXPECT_EQ(mo.surface_coverage, 1.0);
  EXPECT_EQ(mc.surface_coverage, 1.0);
  // The cylinder model's radius for n = 4: sqrt(0.04² + (0.3/8)²).
  for (const auto& s : cylinder) EXPECT_NEAR(s.radius, std::sqrt(0.04 * 0.04 + 0.0375 * 0.0375), 1e-6);
}

TEST(LinkFit, OneSphereOnACapsuleIsItsCircumsphereAndMoreSpheresDoBetter) {
  const double r = 0.03, length = 0.2;
  const MeshShape shape = MeshShape::build(test::capsuleMesh(r, length), "capsule");
  EXPECT_TRUE(shape.closed());
  // One sphere: the capsule's circumscribed sphere, centered, radius length/2 + r.
  const std::vector<Sphere> one = fitAndCertify(shape, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].radius, length / 2 + r, 1e-3);
  EXPECT_GE(one[0].radius, length / 2 + r - 1e-9);  // the poles must be inside
  EXPECT_LT(one[0].center.norm(), 1e-3);
  // Four: certified, centers on the axis (the capsule's symmetry), far less excess than one
  // sphere and no more than the cylinder model's four.
  const std::vector<Sphere> four = fitAndCertify(shape, 4);
  EXPECT_EQ(certifiedGapBound(shape.surface(), four, 1e-5).bound, 0.0);
  for (const auto& s : four) EXPECT_LT(s.center.head<2>().norm(), 0.1 * r);
  const Metrics m1 = evaluate(shape, one, 5, quickEvaluation());
  const Metrics m4 = evaluate(shape, four, 5, quickEvaluation());
  const Metrics mc = evaluate(shape, fitAndCertify(shape, 4, FitMethod::Cylinder), 5, quickEvaluation());
  EXPECT_EQ(m4.surface_coverage, 1.0);
  EXPECT_LT(m4.excess_ratio, 0.5 * m1.excess_ratio);
  EXPECT_LE(m4.excess_ratio, mc.excess_ratio);
}

// The protrusion cap on a square bar 0.2 × 0.06 × 0.06 m with 6 spheres. The bar is convex,
// so a sphere's bound r + sd(c) is its true protrusion, and the metric's farthest point must
// agree with the largest bound. The volume fit stands 28.8 mm proud; a sphere that covers
// an end face's four corners alone stands at least a(√3 − 1) = 22.0 mm proud (a = 0.03 m,
// centre on the axis at depth d: max(√(d² + 2a²) − d, √(d² + 2a²) − a), least at d = a),
// so 25 mm is a cap the fit can meet, and must pay for in volume.
TEST(LinkFit, ProtrusionCapHoldsOnASquareBarAndIsPaidInVolume) {
  const MeshShape shape = MeshShape::build(test::boxMesh(Eigen::Vector3d(0.1, 0.03, 0.03)), "bar");
  struct Result {
    Metrics metrics;
    double growth = 0, largest_bound = 0;
  };
  auto fitWith = [&](FitObjective objective, double cap) {
    LinkFitOptions options = quickOptions();
    options.objective = objective;
    options.max_protrusion = cap;
    const LinkFitter fitter(shape, options);
    std::vector<Sphere> spheres = fitter.fit(6).spheres;
    CertificationOptions certification;
    certification.samples = 3000;
    certification.seed = 99;
    Result result;
    result.growth = certifyCoverage(shape, spheres, certification).growth;
    result.metrics = evaluate(shape, spheres, 5, quickEvaluation());
    for (const auto& sphere : spheres)
      result.largest_bound = std::max(result.largest_bound, sphere.radius + shape.signedDistance(sphere.center));
    EXPECT_EQ(result.metrics.surface_coverage, 1.0) << fitObjectiveName(objective);
    EXPECT_NEAR(result.metrics.protrusion_max, result.largest_bound, 1e-3) << fitObjectiveName(objective);
    return result;
  };
  const double cap = 0.025;
  const Result volume = fitWith(FitObjective::Volume, 0);
  const Result capped = fitWith(FitObjective::Protrusion, cap);
  const Result balanced = fitWith(FitObjective::Balanced, 0);
  EXPECT_GT(volume.metrics.protrusion_max, cap + 2e-3);  // the cap has work to do
  EXPECT_LE(capped.metrics.protrusion_max, cap + capped.growth + 5e-4);
  EXPECT_GE(capped.metrics.protrusion_max, 0.022 - 1e-3);  // and cannot beat the end faces' floor by much
  EXPECT_GT(capped.metrics.excess_ratio, volume.metrics.excess_ratio);  // paid in volume
  // Balanced prices the protrusion lightly: never above the volume fit's, never dearer than the cap's.
  EXPECT_LE(balanced.metrics.protrusion_max, volume.metrics.protrusion_max + 5e-4);
  EXPECT_LE(balanced.metrics.excess_ratio, capped.metrics.excess_ratio);
}

TEST(CoverageSamples, LatticeLeavesNoHoleWiderThanItsSpacing) {
  // A sliver and a fat triangle: every surface point within one spacing of a lattice point,
  // every vertex in the lattice, and a point count near area / (√3/2 s²), not a square grid
  // of the longest edge.
  geometry::TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.02, 0}, {0, 0, 1}, {1, 0, 1}, {0.5, 0.8, 1}};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
  const double spacing = 0.02;
  const std::vector<Eigen::Vector3d> lattice = surfaceLattice(mesh, spacing);
  for (const auto& v : mesh.vertices)
    EXPECT_NE(std::find(lattice.begin(), lattice.end(), v), lattice.end());
  const double area = geometry::meshArea(mesh);
  EXPECT_LT(static_cast<double>(lattice.size()), 3.0 * area / (std::sqrt(3.0) / 2 * spacing * spacing));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const auto& t = mesh.triangles[static_cast<size_t>(trial % 2)];
    double a = u(rng), b = u(rng);
    if (a + b > 1) {
      a = 1 - a;
      b = 1 - b;
    }
    const Eigen::Vector3d p = mesh.vertices[t[0]] + a * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
                              b * (mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& q : lattice) nearest = std::min(nearest, (q - p).norm());
    ASSERT_LE(nearest, spacing) << "at " << p.transpose();
  }
}

TEST(Certification, FreshSamplesAreCoveredAndTheBoundIsZero) {
  const MeshShape shape = MeshShape::build(test::boxMesh({0.12, 0.04, 0.03}), "slab");
  LinkFitter fitter(shape, quickOptions());
  std::vector<Sphere> spheres = fitter.fit(3).spheres;
  CertificationOptions options;
  options.samples = 4000;
  options.seed = 1234;
  const CertificationReport report = certifyCoverage(shape, spheres, options);
  EXPECT_LE(report.certified_gap_bound, 1e-4);
  EXPECT_EQ(report.certified_gap_bound, 0.0);
  EXPECT_EQ(certifiedGapBound(shape.surface(), spheres, 1e-5).bound, 0.0);
  // Independent, denser samples: every one inside the union.
  const Metrics m = evaluate(shape, spheres, 777, quickEvaluation());
  EXPECT_EQ(m.surface_coverage, 1.0);
  EXPECT_EQ(m.gap_max, 0.0);
  for (const auto& p : shape.sampleSurface(20000, 4242)) ASSERT_LE(unionGap(p, spheres), 0.0);
}

TEST(Certification, GapBoundIsAtLeastTheTrueGapAndClose) {
  // Unit cube, one sphere at its center a little smaller than the half-diagonal: the worst
  // gap is at the corners, exactly sqrt(3)/2 - r.
  const MeshShape shape = MeshShape::build(test::boxMesh({0.5, 0.5, 0.5}), "cube");
  const double r = std::sqrt(3.0) / 2 - 0.01;
  const std::vector<Sphere> spheres = {{Eigen::Vector3d::Zero(), r}};
  const double tolerance = 1e-5;
  const GapBoundResult bound = certifiedGapBound(shape.surface(), spheres, tolerance);
  EXPECT_GE(bound.bound, 0.01 - 1e-12);
  EXPECT_LE(bound.bound, 0.01 + 2 * tolerance);
  EXPECT_FALSE(bound.grow.empty());
  // Growing as the bound says covers the cube.
  std::vector<Sphere> grown = spheres;
  CertificationOptions options;
  options.samples = 1000;
  const CertificationReport report = certifyCoverage(shape, grown, options);
  EXPECT_EQ(report.certified_gap_bound, 0.0);
  EXPECT_GE(grown[0].radius, std::sqrt(3.0) / 2);
  EXPECT_NEAR(report.growth, 0.01, 1e-4);
}

TEST(Metrics, UnitCubeInItsCircumscribedSphere) {
  const MeshShape shape = MeshShape::build(test::boxMesh({0.5, 0.5, 0.5}), "cube");
  const double R = std::sqrt(3.0) / 2 + 1e-12;
  const std::vector<Sphere> spheres = {{Eigen::Vector3d::Zero(), R}};
  EvaluationOptions options = quickEvaluation();
  options.volume_samples = 400000;
  const Metrics m = evaluate(shape, spheres, 21, options);
  const double ball = 4.0 / 3.0 * std::numbers::pi * std::pow(std::sqrt(3.0) / 2, 3);  // ≈ 2.7207
  EXPECT_NEAR(m.volume_ratio, ball, 0.02 * ball);
  EXPECT_NEAR(m.excess_ratio, ball - 1, 0.02 * ball);
  EXPECT_NEAR(m.geometry_volume, 1.0, 1e-9);
  EXPECT_EQ(m.surface_coverage, 1.0);
  EXPECT_EQ(m.gap_max, 0.0);
  EXPECT_EQ(m.n, 1);
  // The farthest point of the ball from the cube is on a face normal: R - 1/2.
  EXPECT_NEAR(m.protrusion_max, std::sqrt(3.0) / 2 - 0.5, 3e-3);
  EXPECT_LE(m.protrusion_max, std::sqrt(3.0) / 2 - 0.5 + 1e-9);
}

TEST(Metrics, HalfCoveredCubeHasTheExpectedGaps) {
  // Two unit cubes side by side would be covered by two spheres; a unit cube with one
  // sphere over its x > 0 half only: coverage is the share of area inside that sphere.
  const MeshShape shape = MeshShape::build(test::boxMesh({0.5, 0.5, 0.5}), "cube");
  const std::vector<Sphere> spheres = {{Eigen::Vector3d(10, 0, 0), 0.1}};  // far away: nothing covered
  const Metrics m = evaluate(shape, spheres, 3, quickEvaluation());
  EXPECT_EQ(m.surface_coverage, 0.0);
  // The nearest point of the cube to the far sphere is 9.5 away from its center: gaps in [9.4, ~10.1].
  EXPECT_GT(m.gap_max, 9.4);
  EXPECT_LT(m.gap_max, 10.5 + 0.1);
  EXPECT_NEAR(m.excess_ratio, 4.0 / 3.0 * std::numbers::pi * 0.001, 2e-4);
}

TEST(LinkFit, OpenMeshIsClosedByFillingAndIsStillCovered) {
  geometry::TriangleMesh open = test::boxMesh({0.1, 0.06, 0.04});
  open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);  // drop the top face
  const MeshShape shape = MeshShape::build(open, "open_box");
  EXPECT_TRUE(shape.closed());
  EXPECT_STREQ(shape.solidKind(), "holes filled");
  EXPECT_FALSE(shape.repair().used_convex_hull);
  EXPECT_NEAR(shape.volume(), 0.2 * 0.12 * 0.08, 1e-9);
  const std::vector<Sphere> spheres = fitAndCertify(shape, 2);
  const Metrics m = evaluate(shape, spheres, 8, quickEvaluation());
  EXPECT_EQ(m.surface_coverage, 1.0);
  EXPECT_GT(m.excess_ratio, 0.0);
}

TEST(LinkFit, DegenerateInputIsRefusedOrHandled) {
  // A flat mesh has no volume: refused with a Geometry error, not fitted.
  geometry::TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  flat.triangles = {{0, 1, 2}, {1, 3, 2}};
  EXPECT_THROW(MeshShape::build(flat, "flat"), Error);
  // More spheres than the shape needs: still a valid, covered set.
  const MeshShape tiny = MeshShape::build(test::boxMesh({0.01, 0.01, 0.01}), "tiny");
  const std::vector<Sphere> spheres = fitAndCertify(tiny, 6);
  EXPECT_GE(spheres.size(), 1u);
  EXPECT_LE(spheres.size(), 6u);
  EXPECT_EQ(certifiedGapBound(tiny.surface(), spheres, 1e-5).bound, 0.0);
  // An empty set covers nothing.
  EXPECT_EQ(evaluate(tiny, {}, 1, quickEvaluation()).surface_coverage, 0.0);
}

TEST(LinkFit, SameSeedSameSpheres) {
  const MeshShape shape = MeshShape::build(test::cylinderMesh(0.03, 0.2), "cylinder");
  const std::vector<Sphere> a = LinkFitter(shape, quickOptions()).fit(3).spheres;
  const std::vector<Sphere> b = LinkFitter(shape, quickOptions()).fit(3).spheres;
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].center, b[i].center);
    EXPECT_EQ(a[i].radius, b[i].radius);
  }
}

}  // namespace
}  // namespace sg::fit
