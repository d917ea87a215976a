// The report on disk: every image the page shows exists and decodes, every image written
// is on the page, and a simulation section added later keeps the fit section.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/report/canvas.h"
#include "sphereguard/report/report.h"
#include "support/test_support.h"

namespace sg::report {
namespace {

constexpr const char* kMiniUrdf = R"(<?xml version="1.0"?>
<robot name="mini">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <link name="arm">
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>
)";

fit::SphereSet miniSpheres() {
  fit::SphereSet set;
  set.source = "test";
  fit::LinkSpheres base;
  base.link = "base";
  base.spheres = {{Eigen::Vector3d(-0.05, 0, 0), 0.1}, {Eigen::Vector3d(0.05, 0, 0), 0.1}};
  base.metrics.n = 2;
  base.metrics.surface_coverage = 1.0;
  base.metrics.excess_ratio = 1.5;
  fit::LinkSpheres arm;
  arm.link = "arm";
  for (int i = 0; i < 3; ++i) arm.spheres.push_back({Eigen::Vector3d(0, 0, 0.05 + 0.1 * i), 0.065});
  arm.metrics.n = 3;
  arm.metrics.surface_coverage = 0.98;
  arm.metrics.gap_max = 0.002;
  arm.metrics.excess_ratio = 0.8;
  set.links = {base, arm};
  return set;
}

// Every <img src> of the page, relative to the report folder.
std::set<std::string> imageLinks(const std::string& html) {
  std::set<std::string> links;
  const std::regex src("<img src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), src); it != std::sregex_iterator(); ++it)
    links.insert((*it)[1]);
  return links;
}

void expectPageMatchesFiles(const std::filesystem::path& report_dir, const ReportFiles& files) {
  ASSERT_TRUE(std::filesystem::exists(files.index));
  const std::string html = readFile(files.index);
  EXPECT_EQ(html.find("http://"), std::string::npos);  // no network
  EXPECT_EQ(html.find("https://"), std::string::npos);
  const auto links = imageLinks(html);
  for (const auto& link : links) {
    const auto path = report_dir / link;
    ASSERT_TRUE(std::filesystem::exists(path)) << link;
    const Image image = decodePng(readFile(path));
    EXPECT_GT(image.width, 200) << link;
    EXPECT_GT(image.height, 100) << link;
  }
  for (const auto& image : files.images) {
    EXPECT_TRUE(std::filesystem::exists(image)) << image;
    EXPECT_EQ(links.count(image.lexically_relative(report_dir).generic_string()), 1u) << image << " not on the page";
  }
}

class ReportFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    urdf_ = temp_.path() / "mini.urdf";
    writeFileAtomically(urdf_, kMiniUrdf);
    robot_ = robot::RobotModel::load(urdf_);
  }
  test::TempDir temp_;
  std::filesystem::path urdf_;
  robot::RobotModel robot_;
};

TEST_F(ReportFilesTest, FitReportLinksEveryImage) {
  FitReportInput input;
  input.robot = &robot_;
  input.spheres = miniSpheres();
  input.compare = miniSpheres();
  input.compare->links.pop_back();  // the compared set lacks a link: shown as n/a
  const auto dir = temp_.path() / "out" / "report";
  const ReportFiles files = writeFitReport(input, dir);
  // robot, bar chart, one per link.
  EXPECT_EQ(files.images.size(), 4u);
  expectPageMatchesFiles(dir, files);
  const std::string html = readFile(files.index);
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_NE(html.find(">arm</a>"), std::string::npos);
  EXPECT_NE(html.find("98.0 %"), std::string::npos);  // the arm's coverage, flagged
}

TEST_F(ReportFilesTest, PreparedReportAddsTheCylinderModel) {
  FitReportInput input = prepareFitReport(robot_, robot::GeometryKind::Collision, miniSpheres(), std::nullopt, "", 3);
  ASSERT_TRUE(input.cylinder.has_value());
  ASSERT_EQ(input.cylinder->links.size(), 2u);
  for (const auto& link : input.cylinder->links) {
    EXPECT_EQ(link.spheres.size(), input.spheres.find(link.link)->spheres.size()) << link.link;
    EXPECT_GT(link.metrics.n, 0) << link.link;
    // The cylinder model covers its link by construction.
    EXPECT_GT(link.metrics.surface_coverage, 0.999) << link.link;
  }
  const auto dir = temp_.path() / "report";
  expectPageMatchesFiles(dir, writeFitReport(input, dir));
}

config::ControlModel twoArms() {
  config::ControlModel model;
  model.robot_name = "pair";
  for (int side = 0; side < 2; ++side) {
    kin::ChainJoint joint;
    joint.name = side == 0 ? "lj" : "rj";
    joint.link = side == 0 ? "l1" : "r1";
    joint.lower = -3;
    joint.upper = 3;
    joint.max_velocity = 1;
    Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
    mount.translation() = Eigen::Vector3d(0, side == 0 ? 0.3 : -0.3, 0);
    config::ArmModel arm;
    arm.name = side == 0 ? "left" : "right";
    arm.chain = kin::Chain(side == 0 ? "lb" : "rb", mount, {joint}, joint.link, Eigen::Isometry3d::Identity());
    for (int k = 1; k <= 2; ++k) arm.spheres.push_back({{Eigen::Vector3d(0.12 * k, 0, 0), 0.04}, joint.link, 1, 0.025});
    model.arms.push_back(arm);
  }
  return model;
}

sim::Trace syntheticTrace(const std::string& controller, double swing) {
  sim::Trace trace;
  trace.scenario = "same_target";
  trace.controller = controller;
  trace.arm_names = {"left", "right"};
  trace.targets = {Eigen::Vector3d(0.2, 0.05, 0), Eigen::Vector3d(0.2, -0.05, 0)};
  for (int i = 0; i < 60; ++i) {
    sim::TraceSample s;
    s.t = i * trace.dt;
    const double a = swing * i / 59.0;
    s.q = {Eigen::VectorXd::Constant(1, -a), Eigen::VectorXd::Constant(1, a)};
    s.qdot = {Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)};
    s.ee = {Eigen::Vector3d(0.24 * std::cos(a), 0.3 - 0.24 * std::sin(a), 0),
            Eigen::Vector3d(0.24 * std::cos(a), -0.3 + 0.24 * std::sin(a), 0)};
    s.planned_speed = {0.2, 0.2};
    s.commanded_speed = {0.2 * (1 - a), 0.2 * (1 - a)};
    s.sphere_gap = (s.ee[0] - s.ee[1]).norm() - 0.08;
    s.true_distance = s.sphere_gap + 0.01;
    s.beta_min = s.sphere_gap / 0.05;
    s.status = runtime::Status::Ok;
    trace.samples.push_back(s);
  }
  return trace;
}

TEST_F(ReportFilesTest, SimulationSectionKeepsTheFitSection) {
  FitReportInput fit_input;
  fit_input.robot = &robot_;
  fit_input.spheres = miniSpheres();
  const auto dir = temp_.path() / "report";
  const ReportFiles fit_files = writeFitReport(fit_input, dir);

  const config::ControlModel model = twoArms();
  SimReportInput input;
  input.model = &model;
  input.traces = {syntheticTrace("guarded", 0.6), syntheticTrace("none", 0.9)};
  const ReportFiles sim_files = writeSimReport(input, dir);
  // grid + paths + one snapshot strip per controller.
  EXPECT_EQ(sim_files.images.size(), 4u);
  expectPageMatchesFiles(dir, sim_files);
  expectPageMatchesFiles(dir, fit_files);  // still on the page
  const std::string html = readFile(sim_files.index);
  EXPECT_NE(html.find("id=\"simulation\""), std::string::npos);
  EXPECT_NE(html.find("id=\"fit-summary\""), std::string::npos);
}

}  // namespace
}  // namespace sg::report
