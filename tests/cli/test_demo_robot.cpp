// The demo robot (meshes/demo_dual_arm): the committed files are exactly what the generator
// writes, its meshes are valid closed solids of the designed volume, the arms are mirror
// images, and the joint limits and the configured home pose keep it out of collision.
// Kinematics and mesh checks here are the tests' own (urdfdom + Eigen, mesh_checks.cpp).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <set>

#include "sphereguard/common/atomic_file.h"
#include "demo_robot_checks.h"
#include "mesh_checks.h"
#include "sphereguard/robot/demo_robot.h"
#include "support/test_support.h"

namespace sg::test {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
const std::array<std::string, 2> kSides{"left", "right"};

fs::path committedDir() { return sourceDir() / "meshes/demo_dual_arm"; }

TEST(DemoRobot, GeneratorReproducesTheCommittedFilesByteForByte) {
  TempDir tmp;
  const auto written = robot::writeDemoRobot(tmp.path());
  ASSERT_EQ(written.size(), 1u + 3u + 2u * 8u);  // URDF; base, torso, head; 7 links + gripper per arm
  std::set<fs::path> generated;
  for (const auto& path : written) {
    const fs::path relative = fs::relative(path, tmp.path());
    generated.insert(relative);
    const fs::path committed = committedDir() / relative;
    ASSERT_TRUE(fs::exists(committed)) << committed << " is not committed: run 'sphereguard make-demo-robot'";
    EXPECT_TRUE(readFile(path) == readFile(committed))
        << committed << " differs from the generator's output: run 'sphereguard make-demo-robot'";
  }
  // Nothing stale in the committed folder either.
  for (const auto& entry : fs::recursive_directory_iterator(committedDir())) {
    if (!entry.is_regular_file()) continue;
    EXPECT_TRUE(generated.count(fs::relative(entry.path(), committedDir()))) << entry.path() << " is not generated";
  }
}

TEST(DemoRobot, UrdfHasTwoSevenJointArmsWithLimitsAndToolFrames) {
  auto model = parseUrdfFile(demoUrdf());
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(model->getName(), "demo_dual_arm");
  EXPECT_EQ(model->getRoot()->name, "base");
  for (const std::string fixed : {"torso", "head"}) {
    auto link = model->getLink(fixed);
    ASSERT_NE(link, nullptr) << fixed;
    EXPECT_EQ(link->parent_joint->type, urdf::Joint::FIXED) << fixed;
  }
  int revolute = 0;
  for (const auto& [name, joint] : model->joints_) revolute += joint->type == urdf::Joint::REVOLUTE;
  EXPECT_EQ(revolute, 14);
  for (const auto& side : kSides) {
    std::string parent = "torso";
    for (const auto& joint : armJoints(*model, side)) {
      ASSERT_NE(joint, nullptr) << side;
      EXPECT_EQ(joint->type, urdf::Joint::REVOLUTE) << joint->name;
      EXPECT_EQ(joint->parent_link_name, parent) << joint->name;
      parent = joint->child_link_name;
      ASSERT_NE(joint->limits, nullptr) << joint->name;
      EXPECT_LT(joint->limits->lower, joint->limits->upper) << joint->name;
      EXPECT_LE(joint->limits->lower, 0.0) << joint->name << ": the zero pose is within the limits";
      EXPECT_GE(joint->limits->upper, 0.0) << joint->name;
      EXPECT_GE(joint->limits->velocity, 1.5) << joint->name;
      EXPECT_LE(joint->limits->velocity, 2.5) << joint->name;
      EXPECT_GT(joint->limits->effort, 0.0) << joint->name;
      EXPECT_NEAR(Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).norm(), 1.0, 1e-12) << joint->name;
    }
    // Consecutive axes alternate: no two neighbouring joints turn about the same axis.
    const auto joints = armJoints(*model, side);
    for (size_t k = 0; k + 1 < joints.size(); ++k) {
      const Eigen::Vector3d a(joints[k]->axis.x, joints[k]->axis.y, joints[k]->axis.z);
      const Eigen::Vector3d b(joints[k + 1]->axis.x, joints[k + 1]->axis.y, joints[k + 1]->axis.z);
      EXPECT_LT(std::abs(a.dot(b)), 1e-9) << joints[k]->name << " and " << joints[k + 1]->name;
    }
    auto gripper = model->getLink(side + "_gripper");
    ASSERT_NE(gripper, nullptr);
    EXPECT_EQ(gripper->parent_joint->parent_link_name, side + "_link7");
    EXPECT_EQ(gripper->parent_joint->type, urdf::Joint::FIXED);
    auto tool = model->getLink(side + "_tool");
    ASSERT_NE(tool, nullptr);
    EXPECT_EQ(tool->parent_joint->parent_link_name, side + "_gripper");
    EXPECT_EQ(tool->collision, nullptr) << "tool frames carry no geometry";
    EXPECT_EQ(tool->visual, nullptr);
  }
  // Every other link has collision and visual geometry: the same relative mesh file.
  for (const auto& [name, link] : model->links_) {
    if (name.find("_tool") != std::string::npos) continue;
    ASSERT_NE(link->collision, nullptr) << name;
    ASSERT_NE(link->visual, nullptr) << name;
    const auto* collision = dynamic_cast<const urdf::Mesh*>(link->collision->geometry.get());
    const auto* visual = dynamic_cast<const urdf::Mesh*>(link->visual->geometry.get());
    ASSERT_NE(collision, nullptr) << name;
    ASSERT_NE(visual, nullptr) << name;
    EXPECT_EQ(collision->filename, visual->filename) << name;
    EXPECT_TRUE(fs::path(collision->filename).is_relative()) << name;
    EXPECT_TRUE(fs::exists(demoUrdf().parent_path() / collision->filename)) << collision->filename;
  }
}

TEST(DemoRobot, EveryMeshIsAClosedOutwardManifoldWithoutSelfIntersections) {
  auto model = parseUrdfFile(demoUrdf());
  ASSERT_NE(model, nullptr);
  const auto meshes = collisionMeshes(*model, demoUrdf());
  ASSERT_EQ(meshes.size(), 19u);
  for (const auto& [link, mesh] : meshes) {
    SCOPED_TRACE(link);
    ASSERT_FALSE(mesh.triangles.empty());
    EXPECT_LE(mesh.triangles.size(), 5000u);
    const Topology topo = topology(mesh);
    EXPECT_EQ(topo.edges_not_shared_by_two, 0);
    EXPECT_EQ(topo.edges_same_direction, 0);
    EXPECT_EQ(topo.vertices_not_a_single_fan, 0);
    EXPECT_EQ(topo.degenerate_triangles, 0);
    // Euler characteristic of a sphere: every link is one closed shell of genus 0.
    EXPECT_EQ(static_cast<int>(mesh.vertices.size()) - topo.edges + static_cast<int>(mesh.triangles.size()), 2);
    EXPECT_GT(signedVolume(mesh), 0.0) << "normals point inwards";
    EXPECT_EQ(selfIntersections(mesh), 0);
  }
}

TEST(DemoRobot, MeshVolumesMatchTheDesignedSolids) {
  const robot::DemoRobot demo = robot::buildDemoRobot();
  auto model = parseUrdfFile(demoUrdf());
  ASSERT_NE(model, nullptr);
  const auto meshes = collisionMeshes(*model, demoUrdf());
  ASSERT_EQ(demo.meshes.size(), meshes.size());
  for (const auto& m : demo.meshes) {
    const double volume = signedVolume(meshes.at(m.link));
    // Polygons inscribed in the circles lose 0.6 % (32 sides); chords of the profile a bit more.
    EXPECT_NEAR(volume / m.design_volume, 1.0, 0.02) << m.link << ": mesh " << volume << " m^3, design " << m.design_volume;
  }
  // Three solids by hand, from the design's dimensions.
  // Head: neck cylinder r 0.045 on z in [0, 0.08] united with a ball R 0.085 centred at 0.15.
  const double r = 0.045, R = 0.085, c = 0.15;
  const double z_meet = c - std::sqrt(R * R - r * r);  // below it the neck is the wider part
  const double cap = z_meet - (c - R);
  const double head = kPi * r * r * z_meet + 4.0 / 3.0 * kPi * R * R * R - kPi * cap * cap * (3 * R - cap) / 3;
  EXPECT_NEAR(signedVolume(meshes.at("head")) / head, 1.0, 0.02);
  // Torso: 0.22 x 0.26 x 0.55 box with edges rounded to 0.04.
  const double er = 0.04, ex = 0.22 - 2 * er, ey = 0.26 - 2 * er, ez = 0.55 - 2 * er;
  const double torso = ex * ey * ez + 2 * er * (ex * ey + ey * ez + ez * ex) + kPi * er * er * (ex + ey + ez) +
                       4.0 / 3.0 * kPi * er * er * er;
  EXPECT_NEAR(signedVolume(meshes.at("torso")) / torso, 1.0, 0.02);
  // Gripper: palm 0.05 x 0.10 plus two 0.06 x 0.016 fingers, 0.05 thick; flat faces: exact.
  const double gripper = (0.05 * 0.10 + 2 * 0.06 * 0.016) * 0.05;
  EXPECT_NEAR(signedVolume(meshes.at("left_gripper")), gripper, 1e-9);
}

TEST(DemoRobot, RightArmIsTheMirrorImageOfTheLeftArm) {
  auto model = parseUrdfFile(demoUrdf());
  ASSERT_NE(model, nullptr);
  const auto meshes = collisionMeshes(*model, demoUrdf());
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, -1, 1).asDiagonal();
  std::vector<std::string> suffixes;
  for (int k = 1; k <= 7; ++k) suffixes.push_back("_link" + std::to_string(k));
  suffixes.push_back("_gripper");
  // Meshes in their link frames: the right vertex set is the left one with y negated.
  for (const auto& suffix : suffixes) {
    std::set<std::array<double, 3>> left, right;
    for (const auto& v : meshes.at("left" + suffix).vertices) left.insert({v.x(), -v.y(), v.z()});
    for (const auto& v : meshes.at("right" + suffix).vertices) right.insert({v.x(), v.y(), v.z()});
    EXPECT_EQ(left, right) << suffix;
    EXPECT_EQ(meshes.at("left" + suffix).triangles.size(), meshes.at("right" + suffix).triangles.size());
  }
  // Same limits, and at random equal joint values every right frame is the mirrored left one.
  const auto left = armJoints(*model, "left"), right = armJoints(*model, "right");
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(left[k]->limits->lower, right[k]->limits->lower);
    EXPECT_EQ(left[k]->limits->upper, right[k]->limits->upper);
    EXPECT_EQ(left[k]->limits->velocity, right[k]->limits->velocity);
  }
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    JointValues q;
    for (int k = 0; k < 7; ++k) {
      const double value = std::uniform_real_distribution<double>(left[k]->limits->lower, left[k]->limits->upper)(rng);
      q[left[k]->name] = q[right[k]->name] = value;
    }
    const auto frames = linkFrames(*model, q);
    for (const std::string suffix : {"_link1", "_link4", "_link7", "_gripper", "_tool"}) {
      const Eigen::Isometry3d& l = frames.at("left" + suffix);
      const Eigen::Isometry3d& r = frames.at("right" + suffix);
      EXPECT_LT((mirror * l.translation() - r.translation()).norm(), 1e-9) << suffix;
      EXPECT_LT((mirror * l.linear() * mirror - r.linear()).norm(), 1e-9) << suffix;
    }
  }
}

TEST(DemoRobot, ZeroPoseIsHumanScaleWithArmsHangingBesideTheTorso) {
  auto model = parseUrdfFile(demoUrdf());
  ASSERT_NE(model, nullptr);
  const auto meshes = collisionMeshes(*model, demoUrdf());
  const auto frames = linkFrames(*model, {});
  const Eigen::AlignedBox3d torso = boundsOf(placedBody({"torso"}, meshes, frames));
  for (const auto& side : kSides) {
    const double sign = side == "left" ? 1 : -1;
    auto origin = [&](const std::string& joint) {
      return frames.at(model->getJoint(joint)->child_link_name).translation();
    };
    const Eigen::Vector3d shoulder = origin(side + "_joint2"), elbow = origin(side + "_joint4");
    const Eigen::Vector3d wrist = origin(side + "_joint6"), tool = frames.at(side + "_tool").translation();
    EXPECT_NEAR((elbow - shoulder).norm(), 0.30, 0.02) << side << ": upper arm";
    EXPECT_NEAR((wrist - elbow).norm(), 0.28, 0.02) << side << ": forearm";
    EXPECT_GT((tool - shoulder).norm(), 0.6) << side << ": reach";
    EXPECT_LT((tool - shoulder).norm(), 0.9) << side << ": reach";
    EXPECT_GT(shoulder.z(), torso.min().z()) << side;
    EXPECT_LT(shoulder.z(), torso.max().z()) << side;
    EXPECT_LT(tool.z(), shoulder.z() - 0.6) << side << ": hangs down at q = 0";
    // Every moving link clear of the torso's side, on its own side of the robot.
    for (int k = 2; k <= 7; ++k) {
      const Eigen::AlignedBox3d box = boundsOf(placedBody({side + "_link" + std::to_string(k)}, meshes, frames));
      const double inner = sign > 0 ? box.min().y() : -box.max().y();
      EXPECT_GT(inner, torso.max().y() + 0.02) << side << "_link" << k;
    }
  }
}

TEST(DemoRobot, JointLimitsKeepEachArmOffTheBodyAndItself) {
  auto model = parseUrdfFile(demoUrdf());
  ASSERT_NE(model, nullptr);
  const auto meshes = collisionMeshes(*model, demoUrdf());
  // The arms mirror each other (tested above), so the left arm speaks for both. Corners of
  // the limit box (where limit-induced collisions live) and random configurations.
  const auto joints = armJoints(*model, "left");
  std::vector<JointValues> samples;
  for (int corner = 0; corner < 128; ++corner) {
    JointValues q;
    for (int k = 0; k < 7; ++k) q[joints[k]->name] = (corner >> k) & 1 ? joints[k]->limits->upper : joints[k]->limits->lower;
    samples.push_back(q);
  }
  std::mt19937 rng(42);
  for (int i = 0; i < 250; ++i) {
    JointValues q;
    for (const auto& j : joints) q[j->name] = std::uniform_real_distribution<double>(j->limits->lower, j->limits->upper)(rng);
    samples.push_back(q);
  }
  int colliding = 0;
  for (const auto& q : samples) {
    const auto hits = armCollisions(*model, meshes, q, "left");
    if (hits.empty()) continue;
    if (++colliding <= 5) {
      std::string values;
      for (const auto& j : joints) values += " " + std::to_string(q.at(j->name));
      ADD_FAILURE() << "collision " << joined(hits) << " at q =" << values;
    }
  }
  EXPECT_EQ(colliding, 0) << "of " << samples.size() << " configurations";
}

TEST(DemoRobot, ConfiguredHomePoseHasBothHandsInFrontAndTheArmsApart) {
  const YAML::Node config = YAML::LoadFile((sourceDir() / "configs/demo.yaml").string());
  auto model = parseUrdfFile(demoUrdf());
  ASSERT_NE(model, nullptr);
  const auto meshes = collisionMeshes(*model, demoUrdf());
  // The config's arm links exist, and its URDF is the committed one.
  EXPECT_EQ(fs::weakly_canonical(sourceDir() / "configs" / config["urdf"].as<std::string>()),
            fs::weakly_canonical(demoUrdf()));
  for (const auto& side : kSides) {
    const YAML::Node arm = config["arms"][side];
    ASSERT_TRUE(arm) << side;
    for (const char* key : {"base", "tip", "tool"}) EXPECT_NE(model->getLink(arm[key].as<std::string>()), nullptr) << key;
  }
  for (const auto& body : config["body_links"]) EXPECT_NE(model->getLink(body.as<std::string>()), nullptr);

  JointValues q;
  for (const auto& side : kSides) {
    const auto home = config["simulation"]["home"][side].as<std::vector<double>>();
    ASSERT_EQ(home.size(), 7u) << side;
    const auto joints = armJoints(*model, side);
    for (int k = 0; k < 7; ++k) {
      EXPECT_GE(home[k], joints[k]->limits->lower) << joints[k]->name;
      EXPECT_LE(home[k], joints[k]->limits->upper) << joints[k]->name;
      q[joints[k]->name] = home[k];
    }
    EXPECT_TRUE(armCollisions(*model, meshes, q, side).empty()) << side << ": " << joined(armCollisions(*model, meshes, q, side));
  }
  const auto frames = linkFrames(*model, q);
  const Eigen::Vector3d left_tool = frames.at("left_tool").translation(), right_tool = frames.at("right_tool").translation();
  const Eigen::AlignedBox3d torso = boundsOf(placedBody({"torso"}, meshes, frames));
  EXPECT_GT(left_tool.x(), torso.max().x() + 0.1) << "left hand in front of the torso";
  EXPECT_GT(right_tool.x(), torso.max().x() + 0.1) << "right hand in front of the torso";
  EXPECT_NEAR((left_tool - right_tool).norm(), 0.35, 0.05) << "hands apart";
  // Elbows bent.
  EXPECT_GT(q.at("left_joint4"), 0.5);
  // Exact surface distance between the two arms' meshes.
  std::vector<std::string> left_links, right_links;
  for (const auto& body : armBodies("left")) left_links.insert(left_links.end(), body.begin(), body.end());
  for (const auto& body : armBodies("right")) right_links.insert(right_links.end(), body.begin(), body.end());
  const TriMesh left = placedBody(left_links, meshes, frames), right = placedBody(right_links, meshes, frames);
  ASSERT_FALSE(meshesIntersect(left, right));
  const double distance = surfaceDistance(left, right);
  EXPECT_GT(distance, 0.05);
  std::cout << "home: tools " << left_tool.transpose() << " / " << right_tool.transpose() << ", arms "
            << distance << " m apart\n";
}

// The second robot the suite generates (make-demo-robot --variant torso-twin): what it
// advertises, checked with urdfdom and the tests' own mesh code.
TEST(DemoRobot, TorsoTwinIsTheDemoBuiltAnotherWay) {
  TempDir tmp;
  const auto written = robot::writeDemoRobot(tmp.path(), robot::DemoVariant::TorsoTwin);
  ASSERT_EQ(written.size(), 1u + 3u + 2u * 10u);  // URDF; base, torso, head; 7 links, palm, 2 fingers per arm
  EXPECT_EQ(written.front().filename(), "sg_torso_twin.urdf");
  auto model = parseUrdfFile(written.front());
  ASSERT_NE(model, nullptr);
  ASSERT_NE(model->getJoint("torso_yaw"), nullptr);
  EXPECT_EQ(model->getJoint("torso_yaw")->type, urdf::Joint::REVOLUTE);
  EXPECT_EQ(model->getJoint("torso_yaw")->parent_link_name, "base");
  for (const char* side : {"l", "r"}) {
    const std::string s = side;
    EXPECT_EQ(model->getJoint("joint1_" + s)->parent_link_name, "torso");
    EXPECT_EQ(model->getLink("left_link1"), nullptr);  // no side word anywhere
    for (const std::string finger : {"finger_a_", "finger_b_"}) {
      const auto joint = model->getJoint(finger + "joint_" + s);
      ASSERT_NE(joint, nullptr) << finger << s;
      EXPECT_EQ(joint->type, urdf::Joint::PRISMATIC);
      EXPECT_EQ(joint->parent_link_name, "palm_" + s);
      EXPECT_DOUBLE_EQ(joint->limits->upper, 0.015);
      // Each finger opens away from the palm's middle: its axis points from the palm's centre to it.
      const auto meshes = collisionMeshes(*model, written.front());
      const TriMesh& mesh = meshes.at(finger + s);
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const auto& v : mesh.vertices) centre += v;
      centre /= static_cast<double>(mesh.vertices.size());
      EXPECT_GT(centre.y() * joint->axis.y, 0.0) << finger << s;
    }
  }
  const auto meshes = collisionMeshes(*model, written.front());
  // The torso is open at the bottom (its boundary is the flat bottom's rim), every other mesh closed.
  for (const auto& [link, mesh] : meshes) {
    const Topology topo = topology(mesh);
    if (link == "torso") EXPECT_GT(topo.edges_not_shared_by_two, 0) << link;
    else EXPECT_EQ(topo.edges_not_shared_by_two, 0) << link;
  }
  // Palm and closed fingers are the demo's gripper cut in three: the same volume.
  const double pieces = signedVolume(meshes.at("palm_l")) + signedVolume(meshes.at("finger_a_l")) +
                        signedVolume(meshes.at("finger_b_l"));
  EXPECT_NEAR(pieces, (0.05 * 0.10 + 2 * 0.06 * 0.016) * 0.05, 1e-9);
  EXPECT_EQ(readFile(tmp.path() / "meshes" / "torso.stl").substr(0, 31), "sphereguard sg_torso_twin torso");
}

}  // namespace
}  // namespace sg::test
