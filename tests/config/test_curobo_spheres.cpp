// cuRobo collision_spheres: import of cuRobo's own Franka set, export, and back.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <regex>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/curobo_spheres.h"
#include "sphereguard/config/link_spheres.h"
#include "support/test_support.h"
#include "synthetic_model.h"

namespace {

size_t totalSpheres(const std::vector<sg::config::LinkSphereList>& links) {
  size_t n = 0;
  for (const auto& l : links) n += l.spheres.size();
  return n;
}

TEST(CuroboSpheres, ImportsTheFrankaSetAndExportsItBackExactly) {
  SG_REQUIRE_ROBOT_FILE(file, "panda/curobo_franka.yml");
  const auto imported = sg::config::readCuroboSpheres(file);
  // Independent count: every "radius" key under collision_spheres in the raw text.
  const std::string text = sg::readFile(file);
  const std::string section = text.substr(text.find("collision_spheres:"));
  const std::regex radius_key("\"radius\"");
  const auto radius_keys = std::distance(std::sregex_iterator(section.begin(), section.end(), radius_key), std::sregex_iterator());
  EXPECT_EQ(totalSpheres(imported.links), static_cast<size_t>(radius_keys));
  EXPECT_EQ(totalSpheres(imported.links), 61u);  // the README's count of cuRobo's Franka set
  ASSERT_EQ(imported.links.front().link, "panda_link0");
  EXPECT_EQ(imported.links.front().spheres[1].center, Eigen::Vector3d(-0.1, 0.0, 0.085));
  EXPECT_EQ(imported.links.front().spheres[1].radius, 0.03);
  EXPECT_TRUE(imported.warnings.empty());
  EXPECT_FALSE(imported.self_collision_ignore.empty());

  sg::test::TempDir dir;
  const auto exported = dir.path() / "curobo.yml";
  sg::writeFileAtomically(exported, sg::config::toCuroboSpheresYaml(imported.links, "panda"));
  const auto again = sg::config::readCuroboSpheres(exported);
  ASSERT_EQ(again.links.size(), imported.links.size());
  for (size_t l = 0; l < again.links.size(); ++l) {
    EXPECT_EQ(again.links[l].link, imported.links[l].link);
    ASSERT_EQ(again.links[l].spheres.size(), imported.links[l].spheres.size());
    for (size_t s = 0; s < again.links[l].spheres.size(); ++s) {
      EXPECT_EQ(again.links[l].spheres[s].center, imported.links[l].spheres[s].center);
      EXPECT_EQ(again.links[l].spheres[s].radius, imported.links[l].spheres[s].radius);
    }
  }
  // PyYAML (YAML 1.1) reads a float only with a '.': no "1e-05"-style numbers in the export.
  const std::string exported_text = sg::readFile(exported);
  EXPECT_FALSE(std::regex_search(exported_text, std::regex("[0-9]e[-+]")));
}

TEST(CuroboSpheres, NegativeRadiusPlaceholdersAreSkippedAndReported) {
  sg::test::TempDir dir;
  const auto file = dir.path() / "robot.yml";
  sg::writeFileAtomically(file,
                          "robot_cfg:\n  kinematics:\n    collision_spheres:\n"
                          "      link_a:\n        - center: [0, 0, 0]\n          radius: 0.05\n"
                          "        - center: [0.0, 0.0, 0.0]\n          radius: -10.0\n"
                          "      link_b:\n        - {center: [1, 2, 3], radius: -0.01}\n");
  const auto imported = sg::config::readCuroboSpheres(file);
  ASSERT_EQ(imported.links.size(), 1u);
  EXPECT_EQ(imported.links[0].link, "link_a");
  EXPECT_EQ(imported.links[0].spheres.size(), 1u);
  ASSERT_EQ(imported.warnings.size(), 3u);  // two placeholders, one link left empty
  EXPECT_NE(imported.warnings[0].find("line 7"), std::string::npos) << imported.warnings[0];
  EXPECT_NE(imported.warnings[0].find("link_a[1].radius"), std::string::npos) << imported.warnings[0];
  EXPECT_NE(imported.warnings[2].find("link_b"), std::string::npos) << imported.warnings[2];
}

TEST(CuroboSpheres, SpheresInTheirOwnFileAndBadEntries) {
  sg::test::TempDir dir;
  sg::writeFileAtomically(dir.path() / "spheres" / "r.yml", "collision_spheres:\n  l1:\n    - {center: [0, 0, 1], radius: 0.5}\n");
  sg::writeFileAtomically(dir.path() / "robot.yml", "robot_cfg:\n  kinematics:\n    collision_spheres: spheres/r.yml\n");
  const auto imported = sg::config::readCuroboSpheres(dir.path() / "robot.yml");
  ASSERT_EQ(imported.links.size(), 1u);
  EXPECT_EQ(imported.links[0].spheres[0].center.z(), 1.0);

  sg::writeFileAtomically(dir.path() / "bad.yml", "collision_spheres:\n  l1:\n    - {center: [0, nan, 1], radius: 0.5}\n");
  try {
    sg::config::readCuroboSpheres(dir.path() / "bad.yml");
    FAIL();
  } catch (const sg::Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3: collision_spheres.l1[0].center[1]"), std::string::npos) << e.what();
  }
}

TEST(CuroboSpheres, ExportHasOneEntryPerLinkInTheLinksOwnFrame) {
  const auto model = sg::test::syntheticModel(0);
  const std::string text = sg::config::toCuroboSpheresYaml(sg::config::spheresPerLink(model), model.robot_name);
  const YAML::Node root = YAML::Load(text);
  // A bare spheres file: top-level collision_spheres, as cuRobo's spheres/*.yml.
  EXPECT_EQ(root.size(), 1u);
  const YAML::Node spheres = root["collision_spheres"];
  // Every link carrying spheres, exactly once: 8 frames + hand per arm, and the torso.
  EXPECT_EQ(spheres.size(), 2u * 9u + 1u);
  // The hand's sphere is given in the hand's frame: offset * exported = center in frame 7.
  const auto& arm = model.arms[0];
  const Eigen::Vector3d in_hand(spheres["left_hand"][0]["center"][0].as<double>(), spheres["left_hand"][0]["center"][1].as<double>(),
                                spheres["left_hand"][0]["center"][2].as<double>());
  // (Within a picometre per coordinate: exports snap round-trip noise, CentersComeBackAsTheyWentIn.)
  EXPECT_LT((arm.attached_links[0].offset * in_hand - arm.spheres[8].center).norm(), 1e-12);
  // The torso's sphere in the torso frame: its pose is a +0.5 z shift.
  EXPECT_NEAR(spheres["torso"][0]["center"][2].as<double>(), 0.0, 1e-15);
  EXPECT_EQ(spheres["left_link3"][0]["radius"].as<double>(), arm.spheres[3].radius);
}

TEST(CuroboSpheres, CentersComeBackAsTheyWentIn) {
  // A body sphere at (0.01, 0.02, 0.03) in its link, stored in the root frame through a
  // rotated and shifted link pose, comes back in the link frame as the same numbers, not as
  // 0.009999999999999995 (the control model holds root-frame centers; exports undo the pose).
  auto model = sg::test::syntheticModel(0);
  ASSERT_FALSE(model.body_links.empty());
  ASSERT_FALSE(model.body.empty());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.1, -0.3, 0.77);
  model.body_links[0].pose = pose;
  const Eigen::Vector3d in_link(0.01, 0.02, 0.03);
  model.body[0].link = model.body_links[0].link;
  model.body[0].center = pose * in_link;
  const auto lists = sg::config::spheresPerLink(model);
  bool found = false;
  for (const auto& list : lists)
    if (list.link == model.body_links[0].link) {
      found = true;
      EXPECT_EQ(list.spheres[0].center.x(), 0.01);
      EXPECT_EQ(list.spheres[0].center.y(), 0.02);
      EXPECT_EQ(list.spheres[0].center.z(), 0.03);
    }
  EXPECT_TRUE(found);
}

}  // namespace
