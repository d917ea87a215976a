// Whole-robot fits: small two-arm URDFs made of primitives (budgets, determinism across
// threads, mirroring, skipped links, file round trips), the demo robot and the real robots
// of SPHEREGUARD_ROBOTS (certified coverage of every link, optimized against the cylinder
// model, cuRobo).
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <ostream>
#include <set>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/fit/robot_fitter.h"
#include "sphereguard/fit/sphere_set_io.h"
#include "sphereguard/robot/robot_model.h"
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
  options.link.refine_samples = 4000;
  options.link.volume_points = 6000;
  options.link.starts = 2;
  options.link.refined_starts = 1;
  options.link.swaps = 1;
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
  // The body links share one arm's budget, by need: the torso box, alone in its group,
  // gets more than the single sphere an arm link's average share would give it.
  const LinkSpheres* torso = set.find("torso");
  ASSERT_NE(torso, nullptr);
  EXPECT_GE(torso->metrics.n, 2);
  EXPECT_LE(torso->metrics.n, 6);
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

TEST(RobotFit, SpheresGoWhereTheyRemoveTheMostExcess) {
  // One arm of two links: a long thin rod (many spheres pay) and a small cube (one sphere
  // is nearly as good as any number).
  test::TempDir dir;
  const auto model = loadText(dir, R"(<?xml version="1.0"?>
<robot name="need">
  <link name="base"/>
  <link name="rod"><collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.015" length="0.4"/></geometry></collision></link>
  <link name="cube"><collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="rod"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="rod"/><child link="cube"/><origin xyz="0 0 0.45"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>
)");
  RobotFitOptions options = quickOptions();
  options.arms = {{"arm", {"rod", "cube"}}};
  options.body_links.clear();
  options.budget = SphereBudget::Total;
  options.count = 8;
  const SphereSet set = fitRobot(model, options);
  ASSERT_NE(set.find("rod"), nullptr);
  ASSERT_NE(set.find("cube"), nullptr);
  EXPECT_GE(set.find("rod")->metrics.n, 6);
  EXPECT_LE(set.find("cube")->metrics.n, 2);
  EXPECT_LE(set.total.n, 8);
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
  // metrics.json reads back into the same numbers, link by link and in total.
  writeFileAtomically(dir.path() / "metrics.json", json);
  SphereSet read = back;
  readMetricsJson(dir.path() / "metrics.json", read);
  auto expectSame = [](const Metrics& a, const Metrics& b, const std::string& what) {
    EXPECT_EQ(a.n, b.n) << what;
    EXPECT_DOUBLE_EQ(a.excess_ratio, b.excess_ratio) << what;
    EXPECT_DOUBLE_EQ(a.surface_coverage, b.surface_coverage) << what;
    EXPECT_DOUBLE_EQ(a.certified_gap_bound, b.certified_gap_bound) << what;
    EXPECT_DOUBLE_EQ(a.certification_growth, b.certification_growth) << what;
    EXPECT_DOUBLE_EQ(a.surface_area, b.surface_area) << what;
  };
  for (size_t i = 0; i < set.links.size(); ++i) expectSame(set.links[i].metrics, read.links[i].metrics, set.links[i].link);
  expectSame(set.total, read.total, "total");

  // Written with the spheres.yaml it describes, metrics.json pairs only with that text: a
  // fit killed between the two renames leaves new metrics beside an older spheres.yaml.
  const std::string yaml = sphereSetYaml(set);
  writeFileAtomically(dir.path() / "metrics.json", metricsJson(set, yaml));
  SphereSet paired = back;
  EXPECT_TRUE(readMetricsJson(dir.path() / "metrics.json", paired, yaml));
  expectSame(set.total, paired.total, "paired total");
  SphereSet stale = back;
  stale.total.excess_ratio = -1;  // a value the file must not overwrite
  EXPECT_FALSE(readMetricsJson(dir.path() / "metrics.json", stale, yaml + "# another fit\n"));
  EXPECT_EQ(stale.total.excess_ratio, -1);
}

// ---- the demo robot and the real robots ----------------------------------------------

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
  // Lighter than the command's defaults, to keep the tests short (they run in CI on two
  // cores); certification is exact anyway.
  options.link.surface_samples = 1000;
  options.link.refine_samples = 10000;
  options.link.volume_points = 12000;
  options.link.starts = 2;
  options.link.refined_starts = 1;
  options.link.swaps = 0;
  options.certification.samples = 4000;
  options.evaluation.surface_samples = 8000;
  options.evaluation.volume_samples = 80000;
  options.evaluation.protrusion_samples = 2000;
  return options;
}

struct BothFits {
  SphereSet optimized, cylinder;
};

// The optimized fit at a budget, then the paper's cylinder model with the same number of
// spheres on every link (the counts the optimized fit used), both certified on every link
// (arm links and body links); the optimized fit's total excess at most 70% of the cylinder
// model's (the issue's 30%).
BothFits fitBothAndCompare(const std::string& robot, const robot::RobotModel& model, robot::GeometryKind kind,
                           SphereBudget budget, int count) {
  RobotFitOptions options = realRobotOptions(model, kind);
  options.budget = budget;
  options.count = count;
  BothFits fits;
  fits.optimized = fitRobot(model, options);
  options.method = FitMethod::Cylinder;
  // (A finger's spheres are copies along its travel: the count fitted is one copy's.)
  for (const auto& link : fits.optimized.links) options.link_spheres[link.link] = link.metrics.n / link.swept_copies;
  fits.cylinder = fitRobot(model, options);
  EXPECT_FALSE(fits.optimized.links.empty()) << robot;
  for (const auto& arm : options.arms)
    for (const auto& link : arm.links) EXPECT_NE(fits.optimized.find(link), nullptr) << robot << ": arm link " << link;
  expectCertified(fits.optimized);
  expectCertified(fits.cylinder);
  std::cout << "  " << robot << ": total excess optimized " << fits.optimized.total.excess_ratio << " (n "
            << fits.optimized.total.n << "), cylinder " << fits.cylinder.total.excess_ratio << " (n "
            << fits.cylinder.total.n << ")\n";
  // The cylinder model keeps fewer spheres only where that covers with less excess (its
  // smaller spheres may need more copies along a finger's travel: counted per copy).
  auto perCopy = [](const SphereSet& set) {
    int n = 0;
    for (const auto& link : set.links) n += link.metrics.n / link.swept_copies;
    return n;
  };
  EXPECT_LE(perCopy(fits.cylinder), perCopy(fits.optimized)) << robot;
  EXPECT_LE(fits.optimized.total.excess_ratio, 0.7 * fits.cylinder.total.excess_ratio) << robot;
  return fits;
}

TEST(RealRobots, PandaEightPerLinkCertifiedAndBeatsTheCylinderModel) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  const auto model = robot::RobotModel::load(urdf);
  const BothFits fits = fitBothAndCompare("Panda 8/link", model, robot::GeometryKind::Collision, SphereBudget::PerLink, 8);
  ASSERT_GE(fits.optimized.links.size(), 9u);
  for (const auto& link : fits.optimized.links) {
    const LinkSpheres* c = fits.cylinder.find(link.link);
    ASSERT_NE(c, nullptr);
    EXPECT_LE(link.metrics.n / link.swept_copies, 8);
    EXPECT_LE(link.metrics.excess_ratio, 0.7 * c->metrics.excess_ratio) << link.link;
  }
  // foam's engine reaches 0.54 at 8 per link on these meshes; even the lighter test
  // settings must do better.
  EXPECT_LT(fits.optimized.total.excess_ratio, 0.5);
  // The right finger is the left one's mesh turned half a turn: it takes that fit, turned,
  // and is certified on its own mesh (expectCertified above).
  const LinkSpheres* left = fits.optimized.find("panda_leftfinger");
  const LinkSpheres* right = fits.optimized.find("panda_rightfinger");
  ASSERT_NE(left, nullptr);
  ASSERT_NE(right, nullptr);
  EXPECT_NE(right->method.find("the same mesh as panda_leftfinger"), std::string::npos) << right->method;
  EXPECT_EQ(right->spheres.size(), left->spheres.size());
  EXPECT_NEAR(right->metrics.excess_ratio, left->metrics.excess_ratio, 0.02);
}

// The objectives on the Panda's base, the link that stands farthest proud: the balanced
// default lowers its protrusion at a small price in volume, and a cap is met there (the
// base's cylinder radius is 115 mm: 0.3 of it is 34.4 mm).
TEST(RealRobots, PandaBaseProtrusionUnderEachObjective) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  const auto model = robot::RobotModel::load(urdf);
  const std::string base = model.movingAncestor("panda_link0").first;
  auto fitBase = [&](FitObjective objective) {
    RobotFitOptions options;
    options.body_links = {base};
    options.budget = SphereBudget::PerLink;
    options.count = 8;
    options.link.objective = objective;
    const SphereSet set = fitRobot(model, options);
    expectCertified(set);
    EXPECT_EQ(set.links.size(), 1u);
    std::cout << "  " << fitObjectiveName(objective) << ": excess " << set.total.excess_ratio << ", protrusion "
              << set.total.protrusion_max * 1000 << " mm\n";
    return set.total;
  };
  const Metrics volume = fitBase(FitObjective::Volume);
  const Metrics balanced = fitBase(FitObjective::Balanced);
  const Metrics capped = fitBase(FitObjective::Protrusion);
  EXPECT_LT(balanced.protrusion_max, volume.protrusion_max - 3e-3);
  EXPECT_LT(balanced.excess_ratio, volume.excess_ratio + 0.05);
  EXPECT_LE(capped.protrusion_max, volume.protrusion_max - 5e-3);
}

// One robot, one budget (the paper's 10 per arm; the body links share as many): certified
// everywhere and 30% better than the cylinder model.
struct RobotCase {
  const char* name;
  const char* urdf;  // under SPHEREGUARD_ROBOTS; nullptr: the demo robot in the source tree
  robot::GeometryKind kind;
  SphereBudget budget;
  int count;
};

// What ctest and gtest show for a case.
void PrintTo(const RobotCase& c, std::ostream* os) { *os << c.name; }

class RealRobotFit : public ::testing::TestWithParam<RobotCase> {};

TEST_P(RealRobotFit, CertifiedOnEveryLinkAndBeatsTheCylinderModel) {
  const RobotCase& c = GetParam();
  std::filesystem::path urdf = test::demoUrdf();
  if (c.urdf != nullptr) {
    SG_REQUIRE_ROBOT_FILE(path, c.urdf);
    urdf = path;
  }
  fitBothAndCompare(c.name, robot::RobotModel::load(urdf), c.kind, c.budget, c.count);
}

INSTANTIATE_TEST_SUITE_P(
    Robots, RealRobotFit,
    ::testing::Values(
        RobotCase{"demo robot 10/arm", nullptr, robot::GeometryKind::Collision, SphereBudget::PerArm, 10},
        RobotCase{"Baxter collision 10/arm", "baxter/baxter_description/urdf/baxter.urdf", robot::GeometryKind::Collision,
                  SphereBudget::PerArm, 10},
        RobotCase{"Baxter visual 10/arm", "baxter/baxter_description/urdf/baxter.urdf", robot::GeometryKind::Visual,
                  SphereBudget::PerArm, 10},
        RobotCase{"dual UR10e 10/arm", "dual_ur10e/dual_ur10e.urdf", robot::GeometryKind::Collision, SphereBudget::PerArm, 10}),
    [](const ::testing::TestParamInfo<RobotCase>& info) {
      std::string name;
      for (const char* p = info.param.name; *p != 0; ++p)
        if (std::isalnum(static_cast<unsigned char>(*p))) name += *p;
      return name;
    });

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

}  // namespace
}  // namespace sg::fit
