// The renderer against analytic silhouettes: an orthographic view of a sphere is a disc of
// the sphere's radius, of a box a rectangle of two of its sides.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "sphereguard/report/renderer.h"

namespace sg::report {
namespace {

// Icosphere with every vertex on the unit sphere (inscribed), independent of the robot
// layer's circumscribed primitive.
robot::Mesh icosphere(int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  robot::Mesh m;
  m.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : m.vertices) v.normalize();
  m.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return midpoint[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& f : m.triangles) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    m.triangles = next;
  }
  return m;
}

robot::Mesh box(const Eigen::Vector3d& size, const Eigen::Vector3d& center) {
  robot::Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(center + 0.5 * Eigen::Vector3d((i & 1 ? 1 : -1) * size.x(), (i & 2 ? 1 : -1) * size.y(),
                                                        (i & 4 ? 1 : -1) * size.z()));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TEST(ViewAxes, AreRightHandedAndNamed) {
  for (View v : {View::Front, View::Side, View::Top}) {
    const ViewAxes a = viewAxes(v);
    EXPECT_NEAR((a.right.cross(a.up) - a.toward_viewer).norm(), 0.0, 1e-12) << viewLabel(v);
  }
  EXPECT_EQ(viewAxes(View::Front).right, Eigen::Vector3d::UnitX());
  EXPECT_EQ(viewAxes(View::Front).up, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(viewAxes(View::Side).right, Eigen::Vector3d::UnitY());
  EXPECT_EQ(viewAxes(View::Top).up, Eigen::Vector3d::UnitY());
}

TEST(OrthoCamera, ProjectsByHand) {
  const OrthoCamera cam(View::Front, Eigen::Vector3d(0.1, 0.2, 0.3), 500.0, 400, 300);
  // x = 200 + (0.2 − 0.1)·500 = 250, y = 150 − (0.5 − 0.3)·500 = 50, depth = −(y − 0.2) = −0.3.
  const Eigen::Vector3d p = cam.project(Eigen::Vector3d(0.2, 0.5, 0.5));
  EXPECT_NEAR(p.x(), 250.0, 1e-9);
  EXPECT_NEAR(p.y(), 50.0, 1e-9);
  EXPECT_NEAR(p.z(), -0.3, 1e-9);
  const OrthoCamera top(View::Top, Eigen::Vector3d::Zero(), 100.0, 200, 200);
  EXPECT_NEAR(top.toPixel(Eigen::Vector3d(0, 0.5, 7)).y(), 50.0, 1e-9);  // +Y is up in the top view
}

TEST(OrthoCamera, FitKeepsTheMargin) {
  Eigen::AlignedBox3d b(Eigen::Vector3d(-0.1, -0.3, 0.0), Eigen::Vector3d(0.3, 0.1, 0.2));
  // Front view: 0.4 m wide, 0.2 m high into 300 × 300 with 50 px margins → 200/0.4 = 500 px/m.
  EXPECT_NEAR(OrthoCamera::fitScale(View::Front, b, 300, 300, 50), 500.0, 1e-9);
  const OrthoCamera cam = OrthoCamera::fit(View::Front, b, 300, 300, 50);
  EXPECT_NEAR(cam.toPixel(b.min()).x(), 50.0, 1e-9);
  EXPECT_NEAR(cam.toPixel(b.max()).x(), 250.0, 1e-9);
}

TEST(Rasterize, SphereSilhouetteIsTheDiscArea) {
  const robot::Mesh sphere = icosphere(4);
  Scene scene;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.02, -0.03, 0.01);
  pose.linear() *= 0.12;  // radius 0.12 m
  pose.linear() = pose.linear() * Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  scene.meshes.push_back({&sphere, pose, {}});
  for (View v : {View::Front, View::Side, View::Top}) {
    const OrthoCamera cam(v, Eigen::Vector3d::Zero(), 1200.0, 400, 400);  // radius 144 px
    const DepthBuffer depth = rasterize(scene, cam);
    const double expected = M_PI * std::pow(0.12 * 1200.0, 2);
    EXPECT_NEAR(depth.coveredCount() / expected, 1.0, 0.01) << viewLabel(v);
    // Centroid of the silhouette is the projected centre.
    double sx = 0, sy = 0;
    for (int y = 0; y < depth.height; ++y)
      for (int x = 0; x < depth.width; ++x)
        if (depth.covered(x, y)) {
          sx += x + 0.5;
          sy += y + 0.5;
        }
    const Eigen::Vector2d c = cam.toPixel(pose.translation());
    EXPECT_NEAR(sx / depth.coveredCount(), c.x(), 0.3) << viewLabel(v);
    EXPECT_NEAR(sy / depth.coveredCount(), c.y(), 0.3) << viewLabel(v);
  }
}

TEST(Rasterize, BoxSilhouetteIsItsRectangle) {
  const Eigen::Vector3d size(0.2, 0.1, 0.05), center(0.01, -0.02, 0.03);
  const robot::Mesh mesh = box(size, center);
  Scene scene;
  scene.meshes.push_back({&mesh, Eigen::Isometry3d::Identity(), {}});
  const double s = 1500.0;
  struct Case { View view; double w, h; };
  for (const Case& c : {Case{View::Front, size.x(), size.z()}, Case{View::Side, size.y(), size.z()},
                        Case{View::Top, size.x(), size.y()}}) {
    const OrthoCamera cam(c.view, Eigen::Vector3d::Zero(), s, 420, 420);
    const DepthBuffer depth = rasterize(scene, cam);
    const double expected = c.w * s * c.h * s;
    EXPECT_NEAR(depth.coveredCount() / expected, 1.0, 0.01) << viewLabel(c.view);
    // The covered columns start where the box's left side projects.
    const ViewAxes a = viewAxes(c.view);
    const double left = 210 + (a.right.dot(center) - c.w / 2) * s;
    int first = -1;
    for (int x = 0; x < depth.width && first < 0; ++x)
      for (int y = 0; y < depth.height; ++y)
        if (depth.covered(x, y)) {
          first = x;
          break;
        }
    EXPECT_NEAR(first + 0.5, left, 1.0) << viewLabel(c.view);
  }
}

TEST(RenderView, SphereDiscLandsOnItsPixels) {
  Scene scene;
  SceneSphere sphere;
  sphere.center = Eigen::Vector3d(0.05, 0.3, -0.04);
  sphere.radius = 0.06;
  sphere.color = Color{255, 0, 0};
  sphere.fill_alpha = 1.0;
  sphere.outline_color = Color{255, 0, 0};
  scene.spheres.push_back(sphere);
  RenderOptions options;
  options.supersample = 1;
  options.background = Color{255, 255, 255};
  options.scale_bar = false;
  options.axis_triad = false;
  const OrthoCamera cam(View::Front, Eigen::Vector3d::Zero(), 1000.0, 300, 300);
  const Image image = renderView(scene, cam, options);
  double area = 0, sx = 0, sy = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y) == Color{255, 0, 0}) {
        area += 1;
        sx += x + 0.5;
        sy += y + 0.5;
      }
  // Centre by hand: x = 150 + 0.05·1000 = 200, y = 150 + 0.04·1000 = 190; radius 60 px.
  EXPECT_NEAR(sx / area, 200.0, 0.3);
  EXPECT_NEAR(sy / area, 190.0, 0.3);
  EXPECT_NEAR(std::sqrt(area / M_PI), 60.0, 1.0);
}

TEST(RenderView, DepthTestHidesASphereBehindTheMesh) {
  // Camera on the −Y side: the box at y = −0.2 is in front of the sphere at y = +0.2.
  const robot::Mesh mesh = box(Eigen::Vector3d(0.2, 0.05, 0.2), Eigen::Vector3d(0, -0.2, 0));
  const Color red{255, 0, 0};
  auto centreColour = [&](bool depth_test) {
    Scene scene;
    scene.meshes.push_back({&mesh, Eigen::Isometry3d::Identity(), Color{128, 128, 128}});
    SceneSphere s;
    s.center = Eigen::Vector3d(0, 0.2, 0);
    s.radius = 0.05;
    s.color = red;
    s.fill_alpha = 0.8;
    s.depth_test = depth_test;
    scene.spheres.push_back(s);
    RenderOptions options;
    options.supersample = 1;
    options.scale_bar = options.axis_triad = false;
    return renderView(scene, OrthoCamera(View::Front, Eigen::Vector3d::Zero(), 1000.0, 300, 300), options).at(150, 150);
  };
  const Color over = centreColour(false), tested = centreColour(true);
  EXPECT_GT(over.r - over.g, 120);   // drawn over the mesh: mostly red
  EXPECT_LT(tested.r - tested.g, 110);  // behind it: the mesh shows through
  EXPECT_GT(tested.r - tested.g, 10);   // but still faintly there
}

TEST(ScaleBar, PicksOneTwoFiveMillimetres) {
  EXPECT_DOUBLE_EQ(scaleBarMeters(1000.0, 100.0), 0.1);   // 100 px = 100 mm exactly
  EXPECT_DOUBLE_EQ(scaleBarMeters(1000.0, 180.0), 0.2);   // 180 mm → 200 mm
  EXPECT_DOUBLE_EQ(scaleBarMeters(2000.0, 90.0), 0.05);   // 45 mm → 50 mm
}

}  // namespace
}  // namespace sg::report
