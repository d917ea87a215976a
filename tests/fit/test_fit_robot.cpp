// Whole-robot fits: small two-arm URDFs made of primitives (budgets, determinism across
// threads, mirroring, skipped links, file round trips) and the real robots of
// SPHEREGUARD_ROBOTS (certified coverage, optimized against the cylinder model, cuRobo).
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <set>

#include "common/atomic_file.h"
#include "common/error.h"
#include "fit/robot_fitter.h"
#include "fit/sphere_set_io.h"
#include "robot/robot_model.h"
#include "support/test_support.h"

namespace sg::fit {
namespace {

// Two 3-link arms on a torso at y = ±0.3. Each link carries a box off its axis and a
// cylinder; `mirrored` puts the right arm's boxes at -y (a true mirror image), otherwise
// both arms are identical copies (not mirror images).
std::string twoArmUrdf(bool mirrored, bool broken_link = false) {
  std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"two_arms\">\n  <link name=\"torso\"><collision><geometry><box size=\"0.2 0.3 0.4\"/></geometry></collision></link>\n";
  for (const std::string side : {"left", "right"}) {
    const double sign = side == "left" ? 1.0 : -1.0;
    const double box_y = mirrored ? 0.02 * sign : 0.02;
    std::string parent = "torso";
    for (int i = 1; i <= 3; ++i) {
      const std::string link = side + "_link" + std::to_string(i);
      urdf += "  <link name=\"" + link + "\">\n";
      if (!(broken_link && side == "left" && i == 2)) {
        urdf += "    <collision><origin xyz=\"0 0 0.1\"/><geometry><cylinder radius=\"0.04\" length=\"0.2\"/></geometry></collision>\n";
        urdf += "    <collision><origin xyz=\"0.03 " + std::to_string(box_y) +
                " 0.15\"/><geometry><box size=\"0.06 0.05 0.08\"/></geometry></collision>\n";
      }
      urdf += "  </link>\n";
      const std::string origin = i == 1 ? "0 " + std::to_string(0.3 * sign) + " 0.2" : "0 0 0.2";
      const std::string axis = i == 2 ? "0 1 0" : "0 0 1";
      urdf += "  <joint name=\"" + link + "_joint\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + link +
              "\"/><origin xyz=\"" + origin + "\"/><axis xyz=\"" + axis +
              "\"/><limit lower=\"-2\" upper=\"2\" velocity=\"1\" effort=\"1\"/></joint>\n";
      parent = link;
    }
  }
  return urdf + "</robot>\n";
}

robot::RobotModel loadText(const test::TempDir& dir, const std::string& text) {
  const auto path = dir.path() / "robot.urdf";
  writeFileAtomically(path, text);
  return robot::RobotModel::load(path);
}

RobotFitOptions quickOptions() {
  RobotFitOptions options;
  options.arms = {{"left", {"left_link1", "left_link2", "left_link3"}}, {"right", {"right_link1", "right_link2", "right_link3"}}};
  options.body_links = {"torso"};
  options.budget = SphereBudget::PerArm;
  options.count = 6;
  options.seed = 5;
  options.link.surface_samples = 600;
  options.link.volume_points = 6000;
  options.link.evaluations_per_variable = 20;
  options.certification.samples = 2000;
  options.evaluation.surface_samples = 3000;
  options.evaluation.volume_samples = 30000;
  options.evaluation.protrusion_samples = 1000;
  return options;
}

void expectCertified(const SphereSet& set) {
  for (const auto& link : set.links) {
    EXPECT_EQ(link.metrics.certified_gap_bound, 0.0) << link.link;
    EXPECT_EQ(link.metrics.surface_coverage, 1.0) << link.link;
  }
}

TEST(RobotFit, PerArmBudgetIsSpentAndEveryLinkCertified) {
  test::TempDir dir;
  const auto model = loadText(dir, twoArmUrdf(true));
  const SphereSet set = fitRobot(model, quickOptions());
  ASSERT_EQ(set.links.size(), 7u);
  int left = 0, right = 0;
  for (const auto& link : set.links) {
    EXPECT_GE(link.metrics.n, 1) << link.link;
    if (link.link.rfind("left", 0) == 0) left += link.metrics.n;
    if (link.link.rfind("right", 0) == 0) right += link.metrics.n;
  }
  EXPECT_LE(left, 6);  // spheres a fit found useless are dropped, never added
  EXPECT_LE(right, 6);
  EXPECT_GE(left, 4);
  expectCertified(set);
  EXPECT_NEAR(set.total.geometry_volume, [&] {
    double v = 0;
    for (const auto& l : set.links) v += l.metrics.geometry_volume;
    return v;
  }(), 1e-12);
}

TEST(RobotFit, DeterministicForASeedWhateverTheThreads) {
  test::TempDir dir;
  const auto model = loadText(dir, twoArmUrdf(false));
  RobotFitOptions options = quickOptions();
  options.threads = 1;
  const std::string one = sphereSetYaml(fitRobot(model, options));
  options.threads = 2;
  const std::string two = sphereSetYaml(fitRobot(model, options));
  const std::string again = sphereSetYaml(fitRobot(model, options));
  EXPECT_EQ(one, two);
  EXPECT_EQ(two, again);
}

TEST(RobotFit, MirrorsOnlyMirrorImages) {
  test::TempDir dir;
  RobotFitOptions options = quickOptions();
  options.mirror = true;
  {
    const auto model = loadText(dir, twoArmUrdf(true));
    const SphereSet set = fitRobot(model, options);
    EXPECT_NE(set.note.find("mirrored from left"), std::string::npos) << set.note;
    const LinkSpheres* left = set.find("left_link3");
    const LinkSpheres* right = set.find("right_link3");
    ASSERT_TRUE(left && right);
    EXPECT_NE(right->method.find("mirrored"), std::string::npos);
    ASSERT_EQ(left->spheres.size(), right->spheres.size());
    // Link frames are parallel and the plane is y = 0: centers mirror in y, radii (before
    // certification, which found nothing to grow) are equal.
    for (size_t i = 0; i < left->spheres.size(); ++i) {
      EXPECT_NEAR(right->spheres[i].center.y(), -left->spheres[i].center.y(), 1e-6);
      EXPECT_NEAR(right->spheres[i].center.x(), left->spheres[i].center.x(), 1e-6);
      EXPECT_NEAR(right->spheres[i].radius, left->spheres[i].radius, 1e-6);
    }
    expectCertified(set);
  }
  {
    const auto model = loadText(dir, twoArmUrdf(false));
    const SphereSet set = fitRobot(model, options);
    EXPECT_NE(set.note.find("not mirror images"), std::string::npos) << set.note;
    expectCertified(set);
  }
}

TEST(RobotFit, SpheresTotalAndOverrides) {
  test::TempDir dir;
  const auto model = loadText(dir, twoArmUrdf(true));
  RobotFitOptions options = quickOptions();
  options.budget = SphereBudget::Total;
  options.count = 14;
  options.link_spheres = {{"torso", 1}};
  const SphereSet set = fitRobot(model, options);
  EXPECT_LE(set.total.n, 14);
  EXPECT_GE(set.total.n, 10);
  EXPECT_EQ(set.find("torso")->metrics.n, 1);  // a box needs only its circumscribed sphere's count
  expectCertified(set);
}

TEST(RobotFit, LinkWithoutGeometryIsSkippedAndSaid) {
  test::TempDir dir;
  const auto model = loadText(dir, twoArmUrdf(true, true));
  const SphereSet set = fitRobot(model, quickOptions());
  EXPECT_EQ(set.find("left_link2"), nullptr);
  EXPECT_NE(set.note.find("left_link2"), std::string::npos) << set.note;
  EXPECT_EQ(set.links.size(), 6u);
  // Nothing with geometry at all: a Fit error.
  RobotFitOptions none = quickOptions();
  none.arms = {{"left", {"left_link2"}}};
  none.body_links.clear();
  EXPECT_THROW(fitRobot(model, none), Error);
}

TEST(RobotFit, SpheresYamlRoundTripAndMetricsJson) {
  test::TempDir dir;
  const auto model = loadText(dir, twoArmUrdf(true));
  const SphereSet set = fitRobot(model, quickOptions());
  writeFileAtomically(dir.path() / "spheres.yaml", sphereSetYaml(set));
  const SphereSet back = readOurSpheres(dir.path() / "spheres.yaml");
  ASSERT_EQ(back.links.size(), set.links.size());
  for (size_t i = 0; i < set.links.size(); ++i) {
    ASSERT_EQ(back.links[i].spheres.size(), set.links[i].spheres.size());
    for (size_t j = 0; j < set.links[i].spheres.size(); ++j) {
      EXPECT_LT((back.links[i].spheres[j].center - set.links[i].spheres[j].center).norm(), 1e-9);
      EXPECT_GE(back.links[i].spheres[j].radius, set.links[i].spheres[j].radius);  // rounded up
    }
  }
  // The read-back set is still certified on the geometry: evaluate it the way compare does.
  const SphereSet evaluated = evaluateSphereSet(model, back, robot::GeometryKind::Collision, 9, quickOptions().evaluation);
  for (const auto& l : evaluated.links) EXPECT_EQ(l.metrics.surface_coverage, 1.0) << l.link;
  const std::string json = metricsJson(set);
  for (const char* key : {"surface_coverage", "gap_max", "gap_p95", "volume_ratio", "excess_ratio", "protrusion_max",
                          "\"n\"", "fit_seconds", "certified_gap_bound", "\"total\"", "left_link1"})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

// ---- real robots ----------------------------------------------------------------------

RobotFitOptions realRobotOptions(const robot::RobotModel& model, robot::GeometryKind kind) {
  RobotFitOptions options;
  options.geometry = kind;
  std::set<std::string> taken;
  for (const auto& arm : model.proposeArms()) {
    options.arms.push_back({arm.tip_link, armBodies(model, arm.base_link, arm.tip_link)});
    taken.insert(options.arms.back().links.begin(), options.arms.back().links.end());
  }
  for (const auto& link : model.links()) {
    const std::string body = model.movingAncestor(link.name).first;
    if (taken.count(body) || model.rigidBodyMesh(body, kind).empty()) continue;
    taken.insert(body);
    options.body_links.push_back(body);
  }
  // Lighter than the command's defaults, to keep the test short; certification is exact anyway.
  options.link.surface_samples = 1000;
  options.link.volume_points = 12000;
  options.link.evaluations_per_variable = 30;
  options.certification.samples = 4000;
  options.evaluation.surface_samples = 8000;
  options.evaluation.volume_samples = 80000;
  options.evaluation.protrusion_samples = 2000;
  return options;
}

TEST(RealRobots, PandaEightPerLinkCertifiedAndBeatsTheCylinderModel) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  const auto model = robot::RobotModel::load(urdf);
  RobotFitOptions options = realRobotOptions(model, robot::GeometryKind::Collision);
  options.budget = SphereBudget::PerLink;
  options.count = 8;
  const SphereSet optimized = fitRobot(model, options);
  options.method = FitMethod::Cylinder;
  const SphereSet cylinder = fitRobot(model, options);
  ASSERT_GE(optimized.links.size(), 9u);
  expectCertified(optimized);
  expectCertified(cylinder);
  for (const auto& link : optimized.links) {
    const LinkSpheres* c = cylinder.find(link.link);
    ASSERT_NE(c, nullptr);
    std::cout << "  " << link.link << ": optimized excess " << link.metrics.excess_ratio << " (n " << link.metrics.n
              << "), cylinder " << c->metrics.excess_ratio << "\n";
    EXPECT_LE(link.metrics.n, 8);
    EXPECT_LE(link.metrics.excess_ratio, 0.7 * c->metrics.excess_ratio) << link.link;
  }
  std::cout << "  Panda 8/link: total excess optimized " << optimized.total.excess_ratio << ", cylinder "
            << cylinder.total.excess_ratio << "\n";
  EXPECT_LE(optimized.total.excess_ratio, 0.7 * cylinder.total.excess_ratio);
  // foam's engine reaches 0.54 at 8 per link on these meshes; we must not be worse.
  EXPECT_LT(optimized.total.excess_ratio, 0.6);
}

TEST(RealRobots, CuroboFrankaSetIsNotConservative) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  SG_REQUIRE_ROBOT_FILE(curobo, "panda/curobo_franka.yml");
  const auto model = robot::RobotModel::load(urdf);
  const SphereSet theirs = readCuroboSpheres(curobo);
  EXPECT_GE(theirs.links.size(), 10u);
  EvaluationOptions evaluation;
  evaluation.surface_samples = 8000;
  evaluation.volume_samples = 60000;
  const SphereSet evaluated = evaluateSphereSet(model, theirs, robot::GeometryKind::Collision, 1, evaluation);
  // The robots' README measured: cuRobo's set leaves ~97.5% of panda_link0 uncovered.
  const LinkSpheres* base = evaluated.find(model.movingAncestor("panda_link0").first);
  ASSERT_NE(base, nullptr);
  EXPECT_LT(base->metrics.surface_coverage, 0.1);
  EXPECT_GT(base->metrics.gap_max, 0.05);
}

TEST(RealRobots, DualUr10eOptimizedBeatsTheCylinderModel) {
  SG_REQUIRE_ROBOT_FILE(urdf, "dual_ur10e/dual_ur10e.urdf");
  const auto model = robot::RobotModel::load(urdf);
  RobotFitOptions options = realRobotOptions(model, robot::GeometryKind::Collision);
  options.budget = SphereBudget::PerArm;
  options.count = 10;
  const SphereSet optimized = fitRobot(model, options);
  options.method = FitMethod::Cylinder;
  const SphereSet cylinder = fitRobot(model, options);
  expectCertified(optimized);
  std::cout << "  dual UR10e 10/arm: total excess optimized " << optimized.total.excess_ratio << ", cylinder "
            << cylinder.total.excess_ratio << "\n";
  EXPECT_LE(optimized.total.excess_ratio, 0.7 * cylinder.total.excess_ratio);
}

}  // namespace
}  // namespace sg::fit
