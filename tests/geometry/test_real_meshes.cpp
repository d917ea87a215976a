// Real robot meshes (UR10e and Panda collision STLs): closed, positive volume, inside() agrees
// with an independent brute-force ray-parity count; prints build and query costs.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "sphereguard/geometry/mesh_shape.h"
#include "support/test_support.h"

namespace sg::geometry {
namespace {

// A tiny STL reader (binary or ASCII), so that this test does not need the robot layer.
TriangleMesh readStl(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TriangleMesh mesh;
  auto addTriangle = [&mesh](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const int base = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(a);
    mesh.vertices.push_back(b);
    mesh.vertices.push_back(c);
    mesh.triangles.emplace_back(base, base + 1, base + 2);
  };
  if (data.size() >= 84) {
    uint32_t count;
    std::memcpy(&count, data.data() + 80, 4);
    if (data.size() == 84 + 50ull * count) {
      for (uint32_t t = 0; t < count; ++t) {
        const char* record = data.data() + 84 + 50ull * t + 12;  // skip the normal
        Eigen::Vector3d v[3];
        for (int k = 0; k < 3; ++k) {
          float xyz[3];
          std::memcpy(xyz, record + 12 * k, 12);
          v[k] = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
        }
        addTriangle(v[0], v[1], v[2]);
      }
      return mesh;
    }
  }
  std::istringstream text(data);
  std::string word;
  std::vector<Eigen::Vector3d> corners;
  while (text >> word)
    if (word == "vertex") {
      Eigen::Vector3d v;
      text >> v.x() >> v.y() >> v.z();
      corners.push_back(v);
      if (corners.size() == 3) {
        addTriangle(corners[0], corners[1], corners[2]);
        corners.clear();
      }
    }
  return mesh;
}

// A tiny OBJ reader: "v x y z" and "f a b c ..." (fan-triangulated; "a/b/c" forms, 1-based).
TriangleMesh readObj(const std::filesystem::path& path) {
  std::ifstream in(path);
  TriangleMesh mesh;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    if (tag == "v") {
      Eigen::Vector3d v;
      fields >> v.x() >> v.y() >> v.z();
      mesh.vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<int> corners;
      std::string corner;
      while (fields >> corner) corners.push_back(std::stoi(corner.substr(0, corner.find('/'))) - 1);
      for (size_t k = 2; k < corners.size(); ++k) mesh.triangles.emplace_back(corners[0], corners[k - 1], corners[k]);
    }
  }
  return mesh;
}

// Independent inside test: parity of crossings of a fixed, irrational-direction ray with every
// triangle (Möller–Trumbore), no acceleration structure.
bool bruteInside(const TriangleMesh& m, const Eigen::Vector3d& p) {
  const Eigen::Vector3d dir = Eigen::Vector3d(0.5772156649, 0.3183098861, 0.7548776662).normalized();
  int crossings = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]], e1 = m.vertices[t[1]] - a, e2 = m.vertices[t[2]] - a;
    const Eigen::Vector3d h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-18) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = dir.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(q) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

void checkCollisionMesh(const std::filesystem::path& path) {
  SCOPED_TRACE(path.string());
  const TriangleMesh raw = path.extension() == ".obj" ? readObj(path) : readStl(path);
  ASSERT_FALSE(raw.triangles.empty());
  const auto t0 = std::chrono::steady_clock::now();
  const MeshShape shape = MeshShape::build(raw, path.filename().string());
  const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(shape.closed()) << shape.repair().note;
  EXPECT_FALSE(shape.repair().used_convex_hull);
  EXPECT_GT(shape.volume(), 0);
  EXPECT_GT(shape.area(), 0);
  // Closed, outward: the solid is no bigger than its convex hull.
  EXPECT_LE(shape.volume(), meshSignedVolume(convexHull(shape.surface().vertices)) * (1 + 1e-9));

  // Uniform points in the bounds, and points just off the surface where the exact test runs.
  Eigen::AlignedBox3d box = shape.bounds();
  const Eigen::Vector3d pad = 0.05 * box.sizes();
  box.min() -= pad;
  box.max() += pad;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Vector3d> uniform(200000);
  for (auto& p : uniform) p = box.min() + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(box.sizes());
  std::vector<Eigen::Vector3d> normals;
  std::vector<Eigen::Vector3d> near = shape.sampleSurface(50000, 2, normals);
  const double offset = 1e-4 * box.sizes().norm();
  for (size_t i = 0; i < near.size(); ++i) near[i] += (i % 2 ? offset : -offset) * normals[i];

  auto time_ns = [](auto&& fn, size_t n) {
    const auto start = std::chrono::steady_clock::now();
    fn();
    return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / n;
  };
  std::vector<uint8_t> in_uniform, in_near;
  const double uniform_ns = time_ns([&] { in_uniform = insideMany(shape, uniform); }, uniform.size());
  const double near_ns = time_ns([&] { in_near = insideMany(shape, near); }, near.size());
  double sink = 0;
  const size_t distance_count = 20000;
  const double distance_ns = time_ns([&] {
    for (size_t i = 0; i < distance_count; ++i) sink += shape.distanceToSurface(uniform[i]);
  }, distance_count);
  const double signed_ns = time_ns([&] {
    for (size_t i = 0; i < distance_count; ++i) sink += shape.signedDistance(uniform[i]);
  }, distance_count);
  EXPECT_GT(sink, 0);
  std::cout << "[ measure  ] " << path.filename().string() << ": " << raw.triangles.size() << " triangles, "
            << shape.surface().vertices.size() << " vertices after merging, volume " << shape.volume()
            << ", build " << build_ms << " ms; inside() " << uniform_ns << " ns/pt uniform in bounds, " << near_ns
            << " ns/pt near the surface; distanceToSurface() " << distance_ns << " ns; signedDistance() "
            << signed_ns << " ns\n";

  // Near-surface points: the side follows the normal offset; check against brute force too.
  int disagreements = 0;
  for (size_t i = 0; i < 2000; ++i) {
    const bool expected = bruteInside(shape.surface(), near[i]);
    disagreements += (in_near[i] != 0) != expected;
  }
  for (size_t i = 0; i < 2000; ++i) disagreements += (in_uniform[i] != 0) != bruteInside(shape.surface(), uniform[i]);
  EXPECT_EQ(disagreements, 0);
  // Volume fraction of the uniform points matches the polyhedral volume.
  const double fraction = static_cast<double>(std::count(in_uniform.begin(), in_uniform.end(), 1)) / uniform.size();
  EXPECT_NEAR(fraction * box.volume(), shape.volume(), 0.02 * shape.volume() + 4 * std::sqrt(fraction / uniform.size()) * box.volume());
}

// checkCollisionMesh on every file of `dir` ending in `extension`; returns how many.
int checkCollisionMeshesIn(const std::filesystem::path& dir, const std::string& extension) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == extension) {
      checkCollisionMesh(entry.path());
      ++checked;
    }
  return checked;
}

TEST(RealMeshes, Ur10eCollisionMeshesAreClosedSolids) {
  SG_REQUIRE_ROBOT_FILE(dir, "dual_ur10e/meshes/ur10e/collision");
  EXPECT_GE(checkCollisionMeshesIn(dir, ".stl"), 7);
}

TEST(RealMeshes, PandaCollisionMeshesAreClosedSolids) {
  SG_REQUIRE_ROBOT_FILE(dir, "panda/meshes/collision");
  EXPECT_GE(checkCollisionMeshesIn(dir, ".obj"), 5);
}

}  // namespace
}  // namespace sg::geometry
