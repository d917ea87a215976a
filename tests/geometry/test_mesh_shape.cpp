// MeshShape on analytic solids: volumes, areas, inside tests and distances known by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "sphereguard/common/error.h"
#include "sphereguard/geometry/mesh_shape.h"
#include "mesh_builders.h"

namespace sg::geometry {
namespace {

using test::boxMesh;
using test::cylinder;
using test::icosphere;
using test::unitCube;

TEST(MeshShape, UnitCubeVolumeAreaBounds) {
  const MeshShape cube = MeshShape::build(unitCube(), "cube");
  EXPECT_EQ(cube.name(), "cube");
  EXPECT_TRUE(cube.closed());
  EXPECT_FALSE(cube.repair().used_convex_hull);
  EXPECT_FALSE(cube.repair().reoriented);
  EXPECT_EQ(cube.repair().shells, 1);
  EXPECT_NEAR(cube.volume(), 1.0, 1e-12);
  EXPECT_NEAR(cube.area(), 6.0, 1e-12);
  EXPECT_TRUE(cube.bounds().min().isApprox(Eigen::Vector3d::Zero()));
  EXPECT_TRUE(cube.bounds().max().isApprox(Eigen::Vector3d::Ones()));
  EXPECT_EQ(cube.surface().triangles.size(), 12u);
}

TEST(MeshShape, UnitCubeInsideAndDistances) {
  const MeshShape cube = MeshShape::build(unitCube(), "cube");
  EXPECT_TRUE(cube.inside({0.5, 0.5, 0.5}));
  EXPECT_TRUE(cube.inside({0.01, 0.99, 0.5}));
  EXPECT_TRUE(cube.inside({0.5, 0.5, 1e-9}));
  EXPECT_FALSE(cube.inside({0.5, 0.5, -1e-9}));
  EXPECT_FALSE(cube.inside({1.5, 0.5, 0.5}));
  EXPECT_FALSE(cube.inside({-10, 0.5, 0.5}));
  EXPECT_FALSE(cube.inside({std::nan(""), 0.5, 0.5}));

  EXPECT_NEAR(cube.distanceToSurface({0.5, 0.5, 0.5}), 0.5, 1e-12);
  EXPECT_NEAR(cube.distanceToSurface({0.5, 0.2, 0.5}), 0.2, 1e-12);
  EXPECT_NEAR(cube.distanceToSurface({2, 0.5, 0.5}), 1.0, 1e-12);
  EXPECT_NEAR(cube.distanceToSurface({2, 2, 0.5}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(cube.distanceToSurface({2, 2, 2}), std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(cube.closestPoint({2, 0.5, 0.5}).isApprox(Eigen::Vector3d(1, 0.5, 0.5), 1e-12));
  EXPECT_TRUE(cube.closestPoint({-1, -1, 0.3}).isApprox(Eigen::Vector3d(0, 0, 0.3), 1e-12));
  EXPECT_NEAR(cube.signedDistance({0.5, 0.5, 0.5}), -0.5, 1e-12);
  EXPECT_NEAR(cube.signedDistance({0.5, 0.5, 0.9}), -0.1, 1e-12);
  EXPECT_NEAR(cube.signedDistance({0.5, 0.5, 1.25}), 0.25, 1e-12);
}

// The gradient the fit's protrusion bound follows: towards the nearest face inside (the
// depth falls fastest there), away from the nearest boundary point outside, and a finite
// difference of the value agrees with it.
TEST(MeshShape, SignedDistanceGradientOfTheUnitCube) {
  const MeshShape cube = MeshShape::build(unitCube(), "cube");
  Eigen::Vector3d gradient;
  EXPECT_NEAR(cube.signedDistance({0.5, 0.5, 0.9}, gradient), -0.1, 1e-12);
  EXPECT_TRUE(gradient.isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
  EXPECT_NEAR(cube.signedDistance({0.2, 0.5, 0.5}, gradient), -0.2, 1e-12);
  EXPECT_TRUE(gradient.isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12));
  EXPECT_NEAR(cube.signedDistance({2, 2, 0.5}, gradient), std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(gradient.isApprox(Eigen::Vector3d(1, 1, 0).normalized(), 1e-12));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  const double h = 1e-7;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const double value = cube.signedDistance(p, gradient);
    EXPECT_NEAR(value, cube.signedDistance(p), 1e-15);
    EXPECT_NEAR(gradient.norm(), 1.0, 1e-9);
    const double along = (cube.signedDistance(p + h * gradient) - cube.signedDistance(p - h * gradient)) / (2 * h);
    if (std::abs(value) > 1e-3) EXPECT_NEAR(along, 1.0, 1e-4) << p.transpose();  // off the medial planes' kinks
  }
}

// Random points against the analytic membership of a rotated, shifted box: exercises both the
// occupancy grid and the exact test near the faces.
TEST(MeshShape, RotatedBoxInsideMatchesAnalytic) {
  const Eigen::Vector3d half(0.3, 0.05, 0.7);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(3, -2, 1);
  const MeshShape box = MeshShape::build(test::transformed(boxMesh(-half, half), pose), "box");
  EXPECT_NEAR(box.volume(), 8 * half.prod(), 1e-12);

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inside_count = 0;
  const int n = 40000;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    // Concentrated near the box so that a good share lands close to the faces.
    const Eigen::Vector3d local(u(rng) * 0.33, u(rng) * 0.07, u(rng) * 0.75);
    const Eigen::Vector3d p = pose * local;
    points.push_back(p);
    const bool expected = (local.cwiseAbs() - half).maxCoeff() <= 0;
    // Skip points within rounding of a face, where either answer is right.
    if (std::abs((local.cwiseAbs() - half).maxCoeff()) < 1e-12) continue;
    ASSERT_EQ(box.inside(p), expected) << p.transpose();
    inside_count += expected;
  }
  EXPECT_GT(inside_count, n / 4);
  const auto many = insideMany(box, points);
  ASSERT_EQ(many.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) EXPECT_EQ(many[i] != 0, box.inside(points[i]));
}

// Icosphere: the polyhedral volume by an independent formula (sum of face area x plane
// distance / 3), the sphere's volume within tessellation error, and inside() against the
// face planes of the convex polyhedron.
TEST(MeshShape, IcosphereVolumeAndInside) {
  const double r = 0.37;
  const Eigen::Vector3d center(0.1, -0.2, 0.3);
  const TriangleMesh mesh = icosphere(r, 3, center);
  const MeshShape sphere = MeshShape::build(mesh, "icosphere");
  EXPECT_TRUE(sphere.closed());
  EXPECT_FALSE(sphere.repair().reoriented);

  double polyhedral = 0, area = 0;
  std::vector<std::pair<Eigen::Vector3d, double>> planes;  // outward normal, offset
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double face_area = 0.5 * n.norm();
    const Eigen::Vector3d unit = n.normalized();
    polyhedral += face_area * unit.dot(a - center) / 3.0;
    area += face_area;
    planes.emplace_back(unit, unit.dot(a));
  }
  EXPECT_NEAR(sphere.volume(), polyhedral, 1e-12);
  EXPECT_NEAR(sphere.area(), area, 1e-12);
  const double exact = 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_LT(sphere.volume(), exact);
  EXPECT_NEAR(sphere.volume(), exact, 0.01 * exact);  // 1280 faces: about 0.6 % below

  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.1 * r, 1.1 * r);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p = center + Eigen::Vector3d(u(rng), u(rng), u(rng));
    double worst = -1e9;
    for (const auto& [n, d] : planes) worst = std::max(worst, n.dot(p) - d);
    if (std::abs(worst) < 1e-12) continue;
    ASSERT_EQ(sphere.inside(p), worst < 0) << p.transpose();
    if (worst > 0) {
      EXPECT_GT(sphere.signedDistance(p), 0);
    }
  }
  // Distance from the center: between the inradius-ish face distance and r.
  const double d = sphere.distanceToSurface(center);
  EXPECT_LT(d, r);
  EXPECT_GT(d, 0.99 * r);
}

TEST(MeshShape, CylinderPrismVolumeAreaAxis) {
  const double r = 0.05, h = 0.4;
  const int n = 32;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 0).normalized();
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.2, 0.1, -0.3);
  const MeshShape cyl = MeshShape::build(test::transformed(cylinder(r, h, n), pose), "cylinder");
  const double base = 0.5 * n * r * r * std::sin(2 * M_PI / n);
  const double side = 2 * r * std::sin(M_PI / n);
  EXPECT_NEAR(cyl.volume(), base * h, 1e-12);
  EXPECT_NEAR(cyl.area(), 2 * base + n * side * h, 1e-12);
  const auto [centroid, principal] = cyl.principalAxis();
  EXPECT_TRUE(centroid.isApprox(pose * Eigen::Vector3d(0, 0, h / 2), 1e-9));
  EXPECT_NEAR(std::abs(principal.dot(axis)), 1.0, 1e-9);
  EXPECT_NEAR(principal.norm(), 1.0, 1e-12);
  EXPECT_TRUE(cyl.inside(pose * Eigen::Vector3d(0, 0, 0.01)));
  EXPECT_TRUE(cyl.inside(pose * Eigen::Vector3d(0.9 * r * std::cos(M_PI / n), 0, 0.39)));
  EXPECT_FALSE(cyl.inside(pose * Eigen::Vector3d(1.01 * r, 0, 0.2)));
  EXPECT_FALSE(cyl.inside(pose * Eigen::Vector3d(0, 0, h + 1e-6)));
  EXPECT_NEAR(cyl.distanceToSurface(pose * Eigen::Vector3d(0, 0, h + 0.1)), 0.1, 1e-12);
}

TEST(MeshShape, BoxPrincipalAxisIsLongestSide) {
  const MeshShape box = MeshShape::build(boxMesh({0, 0, 0}, {0.1, 0.5, 0.2}), "box");
  const auto [centroid, axis] = box.principalAxis();
  EXPECT_TRUE(centroid.isApprox(Eigen::Vector3d(0.05, 0.25, 0.1), 1e-12));
  EXPECT_NEAR(std::abs(axis.y()), 1.0, 1e-12);
}

TEST(MeshShape, RejectsUnusableInput) {
  auto expectGeometryError = [](const TriangleMesh& m) {
    try {
      MeshShape::build(m, "bad.stl");
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Geometry);
      EXPECT_NE(std::string(e.what()).find("bad.stl"), std::string::npos) << e.what();
    }
  };
  expectGeometryError(TriangleMesh{});
  TriangleMesh nan_mesh = unitCube();
  nan_mesh.vertices[3].x() = std::nan("");
  expectGeometryError(nan_mesh);
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  flat.triangles = {{0, 1, 2}, {1, 3, 2}};
  expectGeometryError(flat);
  TriangleMesh out_of_range = unitCube();
  out_of_range.triangles[0][1] = 8;
  expectGeometryError(out_of_range);
  TriangleMesh only_degenerate;
  only_degenerate.vertices = {{0, 0, 0}, {1, 0, 0}};
  only_degenerate.triangles = {{0, 1, 1}};
  expectGeometryError(only_degenerate);
}

TEST(MeshShape, MoveKeepsQueriesWorking) {
  MeshShape a = MeshShape::build(unitCube(), "cube");
  MeshShape b = std::move(a);
  EXPECT_TRUE(b.inside({0.5, 0.5, 0.5}));
  EXPECT_NEAR(b.distanceToSurface({0.5, 0.5, 2}), 1.0, 1e-12);
  MeshShape c = MeshShape::build(icosphere(1, 1), "s");
  c = std::move(b);
  EXPECT_NEAR(c.volume(), 1.0, 1e-12);
}

// Two threads hammering one shape must get the answers of a single thread.
TEST(MeshShape, ConstQueriesAreThreadSafe) {
  const MeshShape sphere = MeshShape::build(icosphere(0.5, 3), "sphere");
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::vector<Eigen::Vector3d> points(20000);
  for (auto& p : points) p = Eigen::Vector3d(u(rng), u(rng), u(rng));
  std::vector<uint8_t> inside_ref(points.size());
  std::vector<double> dist_ref(points.size()), signed_ref(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    inside_ref[i] = sphere.inside(points[i]);
    dist_ref[i] = sphere.distanceToSurface(points[i]);
    signed_ref[i] = sphere.signedDistance(points[i]);
  }
  std::vector<uint8_t> inside_a(points.size()), inside_b(points.size());
  std::vector<double> dist_a(points.size()), dist_b(points.size()), signed_a(points.size()), signed_b(points.size());
  auto work = [&](std::vector<uint8_t>& in, std::vector<double>& di, std::vector<double>& si, bool reverse) {
    for (size_t k = 0; k < points.size(); ++k) {
      const size_t i = reverse ? points.size() - 1 - k : k;
      in[i] = sphere.inside(points[i]);
      di[i] = sphere.distanceToSurface(points[i]);
      si[i] = sphere.signedDistance(points[i]);
    }
  };
  std::thread ta(work, std::ref(inside_a), std::ref(dist_a), std::ref(signed_a), false);
  std::thread tb(work, std::ref(inside_b), std::ref(dist_b), std::ref(signed_b), true);
  ta.join();
  tb.join();
  EXPECT_EQ(inside_a, inside_ref);
  EXPECT_EQ(inside_b, inside_ref);
  EXPECT_EQ(dist_a, dist_ref);
  EXPECT_EQ(dist_b, dist_ref);
  EXPECT_EQ(signed_a, signed_ref);
  EXPECT_EQ(signed_b, signed_ref);
}

// A freshly built shape queried from two threads at once from the very first call, so that
// any lazily built structure would be built concurrently.
TEST(MeshShape, FirstQueriesFromTwoThreads) {
  for (int round = 0; round < 5; ++round) {
    const MeshShape cyl = MeshShape::build(cylinder(0.1, 0.3, 24), "cyl");
    double d1 = 0, d2 = 0;
    bool i1 = false, i2 = false;
    std::thread t1([&] { d1 = cyl.distanceToSurface({0, 0, 1}); i1 = cyl.inside({0, 0, 0.05}); });
    std::thread t2([&] { d2 = cyl.signedDistance({0, 0, 1}); i2 = cyl.inside({0.5, 0, 0.05}); });
    t1.join();
    t2.join();
    EXPECT_NEAR(d1, 0.7, 1e-12);
    EXPECT_NEAR(d2, 0.7, 1e-12);
    EXPECT_TRUE(i1);
    EXPECT_FALSE(i2);
  }
}

}  // namespace
}  // namespace sg::geometry
