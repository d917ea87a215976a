// buildControlModel on real robots with cuRobo's sphere sets: placement of every sphere,
// export back to cuRobo, the YAML round trip, and the generated ignored pairs checked
// against an independent forward kinematics (the model's own kin::Chain).
#include <gtest/gtest.h>

#include <set>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/config/control_document.h"
#include "sphereguard/config/control_yaml.h"
#include "sphereguard/config/curobo_spheres.h"
#include "sphereguard/config/link_spheres.h"
#include "sphereguard/config/source_hash.h"
#include "sphereguard/model/control_model_builder.h"
#include "support/test_support.h"

namespace {

struct Built {
  sg::robot::RobotModel robot;
  sg::config::CuroboSpheres imported;
  sg::config::ControlDocument model;
  std::vector<std::string> warnings;
};

Built buildFromCurobo(const std::filesystem::path& urdf, const std::filesystem::path& curobo, int samples = 300) {
  Built built{sg::robot::RobotModel::load(urdf), sg::config::readCuroboSpheres(curobo), {}, {}};
  const auto config = sg::model::proposeRobotConfig(built.robot);
  sg::model::BuildOptions options;
  options.pair_samples = samples;
  options.extra_ignored_pairs = built.imported.self_collision_ignore;
  options.warnings = &built.warnings;
  built.model = sg::model::buildControlModel(
      built.robot, config, sg::model::sphereSetFromLinkSpheres(built.imported.links, curobo.string(), "imported curobo"),
      options);
  return built;
}

bool hasPair(const sg::config::ControlModel& model, const std::string& a, const std::string& b, const char* reason = nullptr) {
  for (const auto& p : model.ignored_pairs)
    if (((p.link_a == a && p.link_b == b) || (p.link_a == b && p.link_b == a)) && (reason == nullptr || p.reason == reason))
      return true;
  return false;
}

TEST(ControlModelBuilder, FrankaCuroboImportPlacesEverySphereAndExportsItBack) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  SG_REQUIRE_ROBOT_FILE(curobo, "panda/curobo_franka.yml");
  const Built built = buildFromCurobo(urdf, curobo);
  const auto& model = built.model;
  ASSERT_EQ(model.arms.size(), 1u);
  const auto& arm = model.arms[0];
  EXPECT_EQ(arm.chain.dof(), 7);
  size_t total = 0;
  for (const auto& l : built.imported.links) total += l.spheres.size();
  EXPECT_EQ(arm.spheres.size() + model.body.size(), total);
  // Frames are non-decreasing along the list; the hand rides on frame 7.
  for (size_t i = 1; i < arm.spheres.size(); ++i) EXPECT_LE(arm.spheres[i - 1].frame, arm.spheres[i].frame);
  bool hand_attached = false;
  for (const auto& a : arm.attached_links) hand_attached = hand_attached || (a.link == "panda_hand" && a.frame == 7);
  EXPECT_TRUE(hand_attached);
  EXPECT_EQ(model.source_files.front(), "franka_panda.urdf");
  EXPECT_GT(model.source_files.size(), 8u);  // the URDF and its collision meshes
  EXPECT_FALSE(sg::config::checkSourceHash(model).has_value());

  // Export back to cuRobo: every sphere where it was, to print precision.
  const auto back = sg::config::spheresPerLink(model);
  ASSERT_EQ(back.size(), built.imported.links.size());
  for (const auto& original : built.imported.links) {
    const auto it = std::find_if(back.begin(), back.end(), [&](const auto& l) { return l.link == original.link; });
    ASSERT_NE(it, back.end()) << original.link;
    ASSERT_EQ(it->spheres.size(), original.spheres.size()) << original.link;
    for (size_t s = 0; s < original.spheres.size(); ++s) {
      EXPECT_LT((it->spheres[s].center - original.spheres[s].center).norm(), 1e-12) << original.link << " " << s;
      EXPECT_EQ(it->spheres[s].radius, original.spheres[s].radius);
    }
  }

  // Our YAML round-trips exactly, and the strict reader accepts what the builder made.
  const std::string first = sg::config::toControlYamlText(model);
  EXPECT_EQ(sg::config::toControlYamlText(sg::config::parseControlDocument(first, "panda.yaml")), first);

  // Ignored pairs: the kinematic neighbours are there, cuRobo's own list was merged.
  EXPECT_TRUE(hasPair(model, "panda_link0", "panda_link1", "adjacent"));
  EXPECT_TRUE(hasPair(model, "panda_link6", "panda_link7", "adjacent"));
  EXPECT_TRUE(hasPair(model, "panda_hand", "panda_leftfinger", "adjacent"));
  EXPECT_FALSE(hasPair(model, "panda_link2", "panda_link3", "never"));  // neighbours' neighbours do meet
}

TEST(ControlModelBuilder, DefaultPairsTouchAtHomeByAnIndependentForwardKinematics) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  SG_REQUIRE_ROBOT_FILE(curobo, "panda/curobo_franka.yml");
  const Built built = buildFromCurobo(urdf, curobo, 0);
  const auto& arm = built.model.arms[0];
  Eigen::VectorXd q(arm.chain.dof());
  for (int k = 0; k < q.size(); ++k) {
    const auto& j = arm.chain.joints()[static_cast<size_t>(k)];
    q[k] = (0 >= j.lower && 0 <= j.upper) ? 0.0 : 0.5 * (j.lower + j.upper);
  }
  sg::kin::ChainPose pose(arm.chain.dof());
  arm.chain.forward(q, pose);
  std::map<std::string, std::vector<std::pair<Eigen::Vector3d, double>>> world;
  for (const auto& s : arm.spheres) world[s.link].push_back({pose.frames[static_cast<size_t>(s.frame)] * s.center, s.radius});
  auto touch = [&](const std::string& a, const std::string& b) {
    for (const auto& [ca, ra] : world[a])
      for (const auto& [cb, rb] : world[b])
        if ((ca - cb).norm() < ra + rb) return true;
    return false;
  };
  int default_pairs = 0;
  for (const auto& p : built.model.ignored_pairs) {
    if (p.reason != "default") continue;
    ++default_pairs;
    EXPECT_TRUE(touch(p.link_a, p.link_b)) << p.link_a << " / " << p.link_b;
  }
  // Every arm pair that touches at home is ignored for some reason.
  for (const auto& [a, _] : world)
    for (const auto& [b, __] : world)
      if (a < b && touch(a, b)) {
        EXPECT_TRUE(hasPair(built.model, a, b)) << a << " / " << b;
      }
  EXPECT_GT(default_pairs + static_cast<int>(built.model.ignored_pairs.size()), 0);
}

TEST(ControlModelBuilder, DualUr10eGetsTwoArmsAndDropsCurobosMisspelledLink) {
  SG_REQUIRE_ROBOT_FILE(urdf, "dual_ur10e/dual_ur10e.urdf");
  SG_REQUIRE_ROBOT_FILE(curobo, "dual_ur10e/curobo_dual_ur10e.yml");
  const Built built = buildFromCurobo(urdf, curobo, 200);
  ASSERT_EQ(built.model.arms.size(), 2u);
  std::set<std::string> names{built.model.arms[0].name, built.model.arms[1].name};
  EXPECT_EQ(names, (std::set<std::string>{"left", "right"}));
  bool warned = false;
  for (const auto& w : built.warnings) warned = warned || w.find("no link 'forarm_link'") != std::string::npos;
  EXPECT_TRUE(warned);
  for (const auto& p : built.model.ignored_pairs) {
    EXPECT_NE(p.link_a, "forarm_link");
    EXPECT_NE(p.link_b, "forarm_link");
  }
  // Sampling never brings the two shoulders together, but pairs of different arms are what
  // the dual-arm controller protects: none of them may be ignored as "never".
  EXPECT_FALSE(hasPair(built.model, "shoulder_link", "shoulder_link_1", "never"));
  EXPECT_FALSE(hasPair(built.model, "forearm_link", "forearm_link_1", "never"));
  // Along one arm "never" is still used (e.g. the base against the forearm of the same arm).
  bool same_arm_never = false;
  for (const auto& p : built.model.ignored_pairs) same_arm_never = same_arm_never || p.reason == "never";
  EXPECT_TRUE(same_arm_never);
  const std::string text = sg::config::toControlYamlText(built.model);
  EXPECT_EQ(sg::config::toControlYamlText(sg::config::parseControlDocument(text, "ur.yaml")), text);
}

TEST(ControlModelBuilder, SameSeedSamePairs) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  SG_REQUIRE_ROBOT_FILE(curobo, "panda/curobo_franka.yml");
  const auto a = buildFromCurobo(urdf, curobo, 100).model.ignored_pairs;
  const auto b = buildFromCurobo(urdf, curobo, 100).model.ignored_pairs;
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].link_a + a[i].link_b + a[i].reason, b[i].link_a + b[i].link_b + b[i].reason);
}

}  // namespace
