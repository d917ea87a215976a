// Other tools' sphere files, through the readers compare, report and import use: cuRobo's
// robot configs and bare spheres files read alike, and every reader skips radius <= 0 (the
// placeholders cuRobo pads its tensors with) and says how many it skipped.
#include <gtest/gtest.h>

#include <string>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/fit/sphere_set_io.h"
#include "support/test_support.h"

namespace sg::fit {
namespace {

const char* kSpheres =
    "  base:\n"
    "    - {center: [0, 0, 0.1], radius: 0.2}\n"
    "    - {center: [0, 0, 0.3], radius: -0.01}\n"
    "  arm:\n"
    "    - \"center\": [0.5, 0, 0]\n"
    "      \"radius\": 0.05\n"
    "    - {center: [0.6, 0, 0], radius: 0.0}\n";

TEST(ForeignSpheres, CuroboConfigAndBareFileReadAlikeWithPlaceholdersSkipped) {
  test::TempDir dir;
  // The same map nested under robot_cfg.kinematics (four more spaces per line).
  const std::string all(kSpheres);
  std::string nested;
  for (size_t start = 0; start < all.size();) {
    const size_t end = all.find('\n', start);
    nested += "    " + all.substr(start, end - start + 1);
    start = end + 1;
  }
  writeFileAtomically(dir.path() / "config.yml", "robot_cfg:\n  kinematics:\n    collision_spheres:\n" + nested);
  writeFileAtomically(dir.path() / "bare.yml", std::string("collision_spheres:\n") + kSpheres);
  writeFileAtomically(dir.path() / "referring.yml", "robot_cfg:\n  kinematics:\n    collision_spheres: bare.yml\n");
  for (const char* file : {"config.yml", "bare.yml", "referring.yml"}) {
    const SphereSet set = readSphereSet(dir.path() / file, SphereSetFormat::Curobo);
    ASSERT_EQ(set.links.size(), 2u) << file;
    EXPECT_EQ(set.links[0].link, "base");
    ASSERT_EQ(set.links[0].spheres.size(), 1u) << file;
    EXPECT_DOUBLE_EQ(set.links[0].spheres[0].radius, 0.2);
    ASSERT_EQ(set.links[1].spheres.size(), 1u) << file;  // radius 0 is no sphere either
    EXPECT_DOUBLE_EQ(set.links[1].spheres[0].center.x(), 0.5);
    EXPECT_NE(set.note.find("-0.01 is a placeholder"), std::string::npos) << file << ": " << set.note;
    EXPECT_NE(set.note.find("0 is a placeholder"), std::string::npos) << file << ": " << set.note;
  }
  // Nothing there, or an empty key: named errors, not yaml-cpp's "invalid node".
  writeFileAtomically(dir.path() / "none.yml", "robot_cfg:\n  kinematics:\n    base_link: a\n");
  writeFileAtomically(dir.path() / "null.yml", "collision_spheres:\n");
  for (const char* file : {"none.yml", "null.yml"}) {
    try {
      readSphereSet(dir.path() / file, SphereSetFormat::Curobo);
      ADD_FAILURE() << file << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("collision_spheres"), std::string::npos) << e.what();
    }
  }
}

TEST(ForeignSpheres, SpherizedUrdfSkipsNonPositiveRadiiAndSaysSo) {
  test::TempDir dir;
  writeFileAtomically(dir.path() / "r.urdf",
                      "<robot name=\"r\">\n"
                      "  <link name=\"a\">\n"
                      "    <collision><origin xyz=\"0 0 0.1\"/><geometry><sphere radius=\"0.05\"/></geometry></collision>\n"
                      "    <collision><origin xyz=\"0 0 0.2\"/><geometry><sphere radius=\"-0.01\"/></geometry></collision>\n"
                      "    <collision><origin xyz=\"0 0 0.3\"/><geometry><sphere radius=\"0\"/></geometry></collision>\n"
                      "  </link>\n"
                      "</robot>\n");
  const SphereSet set = readSphereSet(dir.path() / "r.urdf", SphereSetFormat::Urdf);
  ASSERT_EQ(set.links.size(), 1u);
  ASSERT_EQ(set.links[0].spheres.size(), 1u);
  EXPECT_DOUBLE_EQ(set.links[0].spheres[0].center.z(), 0.1);
  EXPECT_NE(set.note.find("2 <sphere> element(s) with radius <= 0 skipped"), std::string::npos) << set.note;
}

}  // namespace
}  // namespace sg::fit
