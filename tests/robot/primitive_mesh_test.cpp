// Primitive tessellations: closed, outward, exact (box) or circumscribing (cylinder, sphere);
// and the topology checker on meshes whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sphereguard/robot/mesh_topology.h"
#include "sphereguard/robot/primitive_mesh.h"

namespace sg::robot {
namespace {

// Distance from the origin to the plane of every face, and the face normal's direction:
// outward means the normal points away from the centre (positive plane offset).
double minFacePlaneDistance(const Mesh& mesh, bool& all_outward) {
  double min_distance = INFINITY;
  all_outward = true;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).normalized();
    const double offset = n.dot(a);
    all_outward = all_outward && offset > 0;
    min_distance = std::min(min_distance, offset);
  }
  return min_distance;
}

TEST(PrimitiveMesh, BoxIsExactClosedOutward) {
  const Mesh box = boxMesh({0.2, 0.4, 0.6});
  EXPECT_EQ(box.triangles.size(), 12u);
  const MeshTopology topo = analyzeTopology(box);
  EXPECT_TRUE(topo.closed());
  EXPECT_NEAR(topo.signed_volume, 0.048, 1e-15);
  bool outward = false;
  EXPECT_NEAR(minFacePlaneDistance(box, outward), 0.1, 1e-15);
  EXPECT_TRUE(outward);
  EXPECT_TRUE(box.bounds().max().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
}

TEST(PrimitiveMesh, CylinderCircumscribesTheTrueCylinder) {
  const double r = 0.06, l = 0.27;
  const Mesh cyl = cylinderMesh(r, l);
  const MeshTopology topo = analyzeTopology(cyl);
  EXPECT_TRUE(topo.closed());
  // Prism over a regular 48-gon whose apothem is r: area = N r² tan(pi/N).
  const double n = kCylinderSegments;
  EXPECT_NEAR(topo.signed_volume, n * r * r * std::tan(std::numbers::pi / n) * l, 1e-12);
  EXPECT_GT(topo.signed_volume, std::numbers::pi * r * r * l);
  // Every side face is tangent to the true cylinder (distance from the axis = r, not less).
  for (const auto& t : cyl.triangles) {
    const Eigen::Vector3d& a = cyl.vertices[t[0]];
    const Eigen::Vector3d normal = (cyl.vertices[t[1]] - a).cross(cyl.vertices[t[2]] - a).normalized();
    if (std::abs(normal.z()) > 0.5) {
      EXPECT_NEAR(normal.dot(a), l / 2, 1e-12);  // caps
    } else {
      EXPECT_NEAR(normal.dot(a), r, 1e-12);      // sides: tangent planes
    }
  }
  // A dense ring of points on the true surface lies inside every face's half-space.
  for (int i = 0; i < 1000; ++i) {
    const double angle = 2 * std::numbers::pi * i / 1000.0;
    const Eigen::Vector3d p(r * std::cos(angle), r * std::sin(angle), l / 2 * std::sin(7.0 * i));
    for (const auto& t : cyl.triangles) {
      const Eigen::Vector3d& a = cyl.vertices[t[0]];
      const Eigen::Vector3d normal = (cyl.vertices[t[1]] - a).cross(cyl.vertices[t[2]] - a).normalized();
      ASSERT_LE(normal.dot(p - a), 1e-12);
    }
  }
}

TEST(PrimitiveMesh, SphereCircumscribesTheTrueSphere) {
  const double r = 0.22;
  const Mesh sphere = sphereMesh(r);
  EXPECT_EQ(sphere.triangles.size(), 20u * 64u);
  const MeshTopology topo = analyzeTopology(sphere);
  EXPECT_TRUE(topo.closed());
  bool outward = false;
  EXPECT_NEAR(minFacePlaneDistance(sphere, outward), r, 1e-12);  // the closest face touches the sphere
  EXPECT_TRUE(outward);
  const double true_volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_GT(topo.signed_volume, true_volume);
  EXPECT_LT(topo.signed_volume, true_volume * 1.02);  // yet tight: a few per mille
}

TEST(MeshTopology, OpenMisorientedAndNonManifoldAreDetected) {
  Mesh box = boxMesh({1, 1, 1});
  Mesh open = box;
  open.triangles.pop_back();
  MeshTopology topo = analyzeTopology(open);
  EXPECT_FALSE(topo.closed());
  EXPECT_EQ(topo.boundary_edges, 3);

  Mesh flipped = box;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  std::swap(flipped.triangles[1][1], flipped.triangles[1][2]);  // one whole face inside out
  topo = analyzeTopology(flipped);
  EXPECT_FALSE(topo.closed());
  EXPECT_EQ(topo.misoriented_edges, 4);  // the face's outline
  EXPECT_EQ(topo.boundary_edges, 0);

  Mesh inside_out = box;
  for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
  topo = analyzeTopology(inside_out);
  EXPECT_TRUE(topo.closed());
  EXPECT_NEAR(topo.signed_volume, -1.0, 1e-12);

  // Triangle soup (every triangle with its own vertices, as STL stores them) is still closed.
  Mesh soup;
  for (const auto& t : box.triangles) {
    const int base = static_cast<int>(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(box.vertices[t[k]]);
    soup.triangles.emplace_back(base, base + 1, base + 2);
  }
  topo = analyzeTopology(soup);
  EXPECT_TRUE(topo.closed());
  EXPECT_EQ(topo.vertices, 8);

  // Two boxes sharing one edge line: that edge has four triangles.
  Mesh two = box;
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.translation() = Eigen::Vector3d(1, 1, 0);
  two.append(box, shift);
  topo = analyzeTopology(two);
  EXPECT_EQ(topo.non_manifold_edges, 1);
  EXPECT_FALSE(topo.closed());
}

TEST(MeshBasics, AppendTransformsAndBoundsOfEmpty) {
  Mesh empty;
  EXPECT_TRUE(empty.bounds().isEmpty());
  Mesh m;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(1, 2, 3);
  m.append(boxMesh({2, 2, 2}), t);
  m.append(boxMesh({2, 2, 2}), Eigen::Isometry3d::Identity());
  EXPECT_EQ(m.triangles.size(), 24u);
  EXPECT_EQ(m.triangles[12][0], 8 + boxMesh({2, 2, 2}).triangles[0][0]);
  EXPECT_TRUE(m.bounds().min().isApprox(Eigen::Vector3d(-1, -1, -1)));
  EXPECT_TRUE(m.bounds().max().isApprox(Eigen::Vector3d(2, 3, 4)));
}

}  // namespace
}  // namespace sg::robot
