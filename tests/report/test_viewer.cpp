// The 3D viewer's parts that need no browser: the display decimation against a sphere whose
// surface is known, the data it inlines (parsed back as JSON), the page it assembles from
// the fragments, and its absence when three.js is missing. The browser test renders it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/report/display_mesh.h"
#include "sphereguard/report/html.h"
#include "sphereguard/report/link_figure.h"
#include "sphereguard/report/viewer.h"
#include "sphereguard/robot/primitive_mesh.h"
#include "support/test_support.h"

namespace sg::report {
namespace {

// A sphere of radius 1 as a fine mesh: an octahedron subdivided `levels` times, projected.
robot::Mesh fineSphere(int levels) {
  robot::Mesh m;
  m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int level = 0; level < levels; ++level) {
    std::vector<Eigen::Vector3i> next;
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return middle[key] = static_cast<int>(m.vertices.size() - 1);
    };
    for (const auto& t : m.triangles) {
      const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    m.triangles = std::move(next);
  }
  return m;
}

TEST(DisplayMesh, KeepsAMeshWithinTheBudgetAsItIs) {
  const robot::Mesh box = robot::boxMesh({0.1, 0.2, 0.3});
  const robot::Mesh out = decimateForDisplay(box, 100);
  EXPECT_EQ(out.triangles.size(), box.triangles.size());
  EXPECT_EQ(out.vertices.size(), box.vertices.size());
}

TEST(DisplayMesh, DecimatedSphereStaysOnItsSurfaceAndUnderTheBudget) {
  const robot::Mesh sphere = fineSphere(6);  // 32768 triangles
  ASSERT_GT(sphere.triangles.size(), 30000u);
  const robot::Mesh out = decimateForDisplay(sphere, 2500);
  EXPECT_LE(out.triangles.size(), 2500u);
  EXPECT_GT(out.triangles.size(), 500u);  // still a sphere, not a handful of faces
  // Cluster means lie a little inside the surface, never far from it.
  double worst = 0;
  for (const auto& v : out.vertices) worst = std::max(worst, std::abs(v.norm() - 1.0));
  EXPECT_LT(worst, 0.02);
  for (const auto& t : out.triangles)
    for (int k = 0; k < 3; ++k) ASSERT_LT(t[k], static_cast<int>(out.vertices.size()));
  // The outline keeps its extent.
  EXPECT_NEAR(out.bounds().diagonal().norm(), sphere.bounds().diagonal().norm(), 0.08);
}

class ViewerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A stand-in three.js: the page only needs the two files to exist and be inlined.
    three_ = temp_.path() / "three";
    std::filesystem::create_directories(three_ / "examples/js/controls");
    writeFileAtomically(three_ / "three.min.js", "var THREE_STANDIN = 1;");
    writeFileAtomically(three_ / "examples/js/controls/OrbitControls.js", "var ORBIT_STANDIN = 1;");
    setenv("SPHEREGUARD_THREE_JS_DIR", three_.c_str(), 1);
  }
  void TearDown() override { unsetenv("SPHEREGUARD_THREE_JS_DIR"); }
  test::TempDir temp_;
  std::filesystem::path three_;
};

TEST_F(ViewerTest, PageInlinesThreeTheDataAndTheScript) {
  const auto dir = temp_.path() / "report";
  std::filesystem::create_directories(dir);
  writeFileAtomically(dir / kViewerFitData, R"({"title":"t","configuration":"zero","bodies":[],"sets":[]})");
  const auto page_path = writeViewer(dir, "robot <x>");
  ASSERT_FALSE(page_path.empty());
  const std::string page = readFile(page_path);
  EXPECT_NE(page.find("var THREE_STANDIN = 1;"), std::string::npos);
  EXPECT_NE(page.find("var ORBIT_STANDIN = 1;"), std::string::npos);
  EXPECT_NE(page.find("const SG_FIT = {\"title\":\"t\""), std::string::npos);
  EXPECT_NE(page.find("const SG_SIM = null;"), std::string::npos);
  EXPECT_NE(page.find("new THREE.WebGLRenderer"), std::string::npos);  // the app script
  EXPECT_NE(page.find("robot &lt;x&gt;"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);  // nothing loaded from elsewhere
}

TEST_F(ViewerTest, NoThreeJsMeansNoPageAndASaidReason) {
  const auto dir = temp_.path() / "report";
  std::filesystem::create_directories(dir);
  writeFileAtomically(dir / kViewerFitData, "{}");
  writeFileAtomically(dir / kViewerFile, "stale");
  setenv("SPHEREGUARD_THREE_JS_DIR", (temp_.path() / "nowhere").c_str(), 1);
  EXPECT_NE(viewerUnavailableReason().find("libjs-three"), std::string::npos);
  EXPECT_TRUE(writeViewer(dir, "robot").empty());
  EXPECT_FALSE(std::filesystem::exists(dir / kViewerFile));
}

constexpr const char* kMiniUrdf = R"(<?xml version="1.0"?>
<robot name="mini">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <link name="arm&lt;/script&gt;">
    <collision><origin xyz="0 0 0.15"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm&lt;/script&gt;"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>
)";

TEST_F(ViewerTest, FitDataHoldsPosedMeshesSpheresAndMarks) {
  const auto urdf = temp_.path() / "mini.urdf";
  writeFileAtomically(urdf, kMiniUrdf);
  const robot::RobotModel robot = robot::RobotModel::load(urdf);
  const RobotBodies bodies(robot, robot::GeometryKind::Collision);
  const std::string arm = "arm</script>";
  fit::SphereSet set;
  fit::LinkSpheres link;
  link.link = arm;
  link.spheres = {{Eigen::Vector3d(0, 0, 0.15), 0.1}};
  set.links = {link};
  LinkFindings findings;
  findings.sphere_protrusion = {0.05};
  findings.worst_gap = 0.003;
  findings.worst_gap_point = Eigen::Vector3d(0.05, 0.05, 0.2);
  ViewerSphereSet viewer_set{"ours", &set, {{arm, findings}}};
  const auto poses = linkPoses(robot, {{"j1", 0.5}});
  const std::string text = viewerFitData(bodies, poses, {viewer_set}, "mini", "zero configuration");
  // Inlined inside <script>: a name must not close it.
  EXPECT_EQ(text.find("</script>"), std::string::npos);
  const auto json = nlohmann::json::parse(text);
  ASSERT_EQ(json["bodies"].size(), 2u);
  const auto& arm_body = json["bodies"][1];
  EXPECT_EQ(arm_body["link"], arm);
  // Position and quaternion of the arm at j1 = 0.5 rad about y.
  const auto& pose = arm_body["pose"];
  EXPECT_NEAR(pose[2].get<double>(), 0.05, 1e-9);
  EXPECT_NEAR(pose[4].get<double>(), std::sin(0.25), 1e-6);
  EXPECT_NEAR(pose[6].get<double>(), std::cos(0.25), 1e-6);
  EXPECT_EQ(arm_body["v"].size() % 3, 0u);
  EXPECT_EQ(arm_body["f"].size(), 36u);  // a box: 12 triangles
  const auto& spheres = json["sets"][0]["links"][arm];
  ASSERT_EQ(spheres["s"].size(), 1u);
  EXPECT_DOUBLE_EQ(spheres["s"][0][3].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(spheres["s"][0][4].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(spheres["gap"][3].get<double>(), 0.003);
}

TEST(HtmlTable, DropsTheColumnsThatAreZeroOnEveryRow) {
  HtmlTable table;
  table.header = {"link", "gap", "excess", "note"};
  table.rows = {{"a", "0.0 mm", "0.310", "x"}, {"b", "<span class=\"bad\">0.00 mm</span>", "0.000", "y"}};
  const auto dropped = table.dropZeroColumns(1);
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0], "gap");
  EXPECT_EQ(table.header, (std::vector<std::string>{"link", "excess", "note"}));
  EXPECT_EQ(table.rows[1], (std::vector<std::string>{"b", "0.000", "y"}));
  EXPECT_TRUE(std::isnan(cellNumber("n/a")));
  EXPECT_DOUBLE_EQ(cellNumber("<b>12.5 mm</b>"), 12.5);
  EXPECT_NE(table.html().find("class=\"table-box\""), std::string::npos);
}

TEST(LinkFigure, LabelsShowThePanelsFigures) {
  LinkFigureRow row;
  row.has_metrics = true;
  row.metrics.protrusion_max = 0.0668;
  row.metrics.gap_max = 0.0012;
  row.findings.protrusion = 0.0673;  // sampled less densely: close, not the same
  row.findings.worst_gap = 0.0011;
  EXPECT_EQ(protrusionTag(row), "+66.8 mm");
  EXPECT_EQ(gapTag(row), "gap 1.2 mm");
  row.has_metrics = false;  // then only the findings have a number
  EXPECT_EQ(protrusionTag(row), "+67.3 mm");
}

}  // namespace
}  // namespace sg::report
