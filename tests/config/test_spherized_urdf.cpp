// Spherized URDF: the demo robot's URDF with spheres in place of its collision geometry
// must parse with urdfdom and keep every joint exactly; small hand-made cases for the
// text processing.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/spherized_urdf.h"
#include "support/test_support.h"

namespace {

using sg::config::LinkSphereList;

TEST(SpherizedUrdf, DemoRobotParsesWithUrdfdomAndKeepsItsJoints) {
  const auto source = sg::test::demoUrdf();
  if (!std::filesystem::exists(source)) GTEST_SKIP() << source << " does not exist yet (make-demo-robot): skipping";
  const std::string source_text = sg::readFile(source);
  const auto original = urdf::parseURDF(source_text);
  ASSERT_TRUE(original);

  // Two spheres on every link that has collision geometry, none on the others.
  std::vector<LinkSphereList> lists;
  std::vector<urdf::LinkSharedPtr> links;
  original->getLinks(links);
  for (const auto& link : links) {
    if (link->collision_array.empty()) continue;
    LinkSphereList list{link->name, {}};
    list.spheres.push_back({Eigen::Vector3d(0.01, -0.02, 0.125), 0.05});
    list.spheres.push_back({Eigen::Vector3d(0, 0, -1.0 / 3.0), 0.0375});
    lists.push_back(list);
  }
  ASSERT_FALSE(lists.empty());

  sg::test::TempDir dir;
  const auto output = dir.path() / "sub" / "demo_spherized.urdf";
  sg::config::ControlModel unused;
  sg::config::SpherizeOptions options;
  options.source_folder = source.parent_path();
  options.output_folder = output.parent_path();
  const auto result = sg::config::spherizeUrdf(source_text, lists, source.string(), options);
  sg::writeFileAtomically(output, result.text);
  const auto spherized = urdf::parseURDF(sg::readFile(output));
  ASSERT_TRUE(spherized) << "urdfdom rejects the spherized URDF";

  EXPECT_EQ(spherized->getName(), original->getName());
  EXPECT_EQ(spherized->joints_.size(), original->joints_.size());
  for (const auto& [name, joint] : original->joints_) {
    const auto other = spherized->getJoint(name);
    ASSERT_TRUE(other) << name;
    EXPECT_EQ(other->type, joint->type) << name;
    EXPECT_EQ(other->parent_link_name, joint->parent_link_name) << name;
    EXPECT_EQ(other->child_link_name, joint->child_link_name) << name;
    const auto& a = joint->parent_to_joint_origin_transform;
    const auto& b = other->parent_to_joint_origin_transform;
    EXPECT_EQ(a.position.x, b.position.x);
    EXPECT_EQ(a.position.y, b.position.y);
    EXPECT_EQ(a.position.z, b.position.z);
    EXPECT_EQ(a.rotation.x, b.rotation.x);
    EXPECT_EQ(a.rotation.w, b.rotation.w);
    EXPECT_EQ(joint->axis.x, other->axis.x);
    EXPECT_EQ(joint->axis.y, other->axis.y);
    EXPECT_EQ(joint->axis.z, other->axis.z);
    if (joint->limits) {
      ASSERT_TRUE(other->limits);
      EXPECT_EQ(joint->limits->lower, other->limits->lower);
      EXPECT_EQ(joint->limits->upper, other->limits->upper);
      EXPECT_EQ(joint->limits->velocity, other->limits->velocity);
    }
  }
  for (const auto& list : lists) {
    const auto link = spherized->getLink(list.link);
    ASSERT_TRUE(link);
    ASSERT_EQ(link->collision_array.size(), 2u) << list.link;
    for (size_t i = 0; i < 2; ++i) {
      const auto& collision = link->collision_array[i];
      ASSERT_EQ(collision->geometry->type, urdf::Geometry::SPHERE);
      EXPECT_EQ(std::static_pointer_cast<urdf::Sphere>(collision->geometry)->radius, list.spheres[i].radius);
      EXPECT_EQ(collision->origin.position.x, list.spheres[i].center.x());
      EXPECT_EQ(collision->origin.position.z, list.spheres[i].center.z());
    }
    // Visual meshes still resolve from the output's folder.
    const auto original_link = original->getLink(list.link);
    ASSERT_EQ(link->visual_array.size(), original_link->visual_array.size());
    for (const auto& visual : link->visual_array)
      if (visual->geometry->type == urdf::Geometry::MESH) {
        const auto& filename = std::static_pointer_cast<urdf::Mesh>(visual->geometry)->filename;
        EXPECT_TRUE(std::filesystem::exists(output.parent_path() / filename)) << filename;
      }
  }
}

TEST(SpherizedUrdf, SelfClosingLinksCommentsAndUnfittedLinks) {
  const std::string urdf =
      "<?xml version=\"1.0\"?>\n<!-- <link name=\"fake\"> in a comment -->\n<robot name=\"r\">\n"
      "  <link name=\"a\"/>\n"
      "  <link name=\"b\">\n    <collision><geometry><box size=\"1 1 1\"/></geometry></collision>\n"
      "    <collision>\n      <geometry><cylinder radius=\"0.1\" length=\"1\"/></geometry>\n    </collision>\n  </link>\n"
      "  <link name=\"c\">\n    <collision><geometry><box size=\"1 1 1\"/></geometry></collision>\n  </link>\n"
      "  <joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
      "  <joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n"
      "</robot>\n";
  std::vector<LinkSphereList> lists = {{"a", {{Eigen::Vector3d(1, 2, 3), 0.5}}},
                                       {"b", {{Eigen::Vector3d::Zero(), 0.25}, {Eigen::Vector3d(0, 0, 1e-5), 0.125}}}};
  const auto result = sg::config::spherizeUrdf(urdf, lists, "r.urdf");
  ASSERT_EQ(result.unfitted_links, std::vector<std::string>{"c"});
  const auto model = urdf::parseURDF(result.text);
  ASSERT_TRUE(model) << result.text;
  EXPECT_EQ(model->getLink("a")->collision_array.size(), 1u);
  EXPECT_EQ(model->getLink("a")->collision_array[0]->origin.position.y, 2.0);
  ASSERT_EQ(model->getLink("b")->collision_array.size(), 2u);
  EXPECT_EQ(model->getLink("b")->collision_array[1]->origin.position.z, 1e-5);
  EXPECT_TRUE(model->getLink("c")->collision_array.empty());  // no spheres: no collision (the default)
  EXPECT_EQ(result.text.find("cylinder"), std::string::npos);
  EXPECT_EQ(result.text.find("<box"), std::string::npos);

  sg::config::SpherizeOptions keep;
  keep.keep_unfitted_collisions = true;
  const auto kept = urdf::parseURDF(sg::config::spherizeUrdf(urdf, lists, "r.urdf", keep).text);
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->getLink("c")->collision_array[0]->geometry->type, urdf::Geometry::BOX);
}

TEST(SpherizedUrdf, UnknownLinksAndBrokenXmlAreErrors) {
  const std::string urdf = "<robot name=\"r\"><link name=\"a\"/></robot>";
  EXPECT_THROW(sg::config::spherizeUrdf(urdf, {{"nope", {{Eigen::Vector3d::Zero(), 0.1}}}}, "r.urdf"), sg::Error);
  try {
    sg::config::spherizeUrdf("<robot name=\"r\">\n<link name=\"a\">\n</robot>", {}, "r.urdf");
    FAIL();
  } catch (const sg::Error& e) {
    EXPECT_EQ(e.kind(), sg::ErrorKind::Urdf);
    EXPECT_NE(std::string(e.what()).find("r.urdf: line 3"), std::string::npos) << e.what();
  }
}

}  // namespace
