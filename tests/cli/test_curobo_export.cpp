// export --format curobo against a written-down emulation of cuRobo's two loaders
// (curobo_loader_emulation.h): the demo, and the Panda and dual UR10e with no config, load
// in the version each file is written for; the emulation itself rejects what cuRobo rejects.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "sphereguard/common/atomic_file.h"
#include "curobo_loader_emulation.h"
#include "xrdf_converter_emulation.h"
#include "reliability/cli_runner.h"
#include "support/test_support.h"

namespace sg::test {
namespace {

namespace fs = std::filesystem;

std::string joined(const std::vector<std::string>& errors) {
  std::string out;
  for (const auto& e : errors) out += "  " + e + "\n";
  return out;
}

void replaceOnce(std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// fit (small budget) then export in both cuRobo versions and as a spheres file.
struct Exported {
  std::string v2, v07, spheres, xrdf;
  fs::path xrdf_file, spheres_yaml;
};
Exported fitAndExport(const fs::path& urdf, const fs::path& dir) {
  Exported out;
  const fs::path fit = dir / "D";
  const CliResult r = runCli({"fit", "--urdf", urdf.string(), "--out", fit.string(), "--no-report", "--spheres-per-arm", "6"},
                             dir / "fit");
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  const std::string spheres = (fit / "spheres.yaml").string();
  for (const auto& [version, file] : {std::pair{std::string("2"), std::string("v2.yml")}, std::pair{std::string("0.7"), std::string("v07.yml")}}) {
    const CliResult e = runCli({"export", "--spheres", spheres, "--format", "curobo", "--curobo-version", version, "--out",
                                (dir / file).string()},
                               dir / ("export_" + file));
    EXPECT_EQ(e.exit_code, 0) << e.stderr_text;
  }
  const CliResult s = runCli({"export", "--spheres", spheres, "--format", "curobo-spheres", "--out", (dir / "spheres.yml").string()},
                             dir / "export_spheres");
  EXPECT_EQ(s.exit_code, 0) << s.stderr_text;
  const CliResult x = runCli({"export", "--spheres", spheres, "--format", "xrdf", "--out", (dir / "robot.xrdf").string()},
                             dir / "export_xrdf");
  EXPECT_EQ(x.exit_code, 0) << x.stderr_text;
  EXPECT_EQ(x.stderr_text.find("warning"), std::string::npos) << x.stderr_text;
  out.v2 = readFile(dir / "v2.yml");
  out.v07 = readFile(dir / "v07.yml");
  out.spheres = readFile(dir / "spheres.yml");
  out.xrdf = readFile(dir / "robot.xrdf");
  out.xrdf_file = dir / "robot.xrdf";
  out.spheres_yaml = spheres;
  return out;
}

// Each sphere link is a URDF link with collision geometry of its own, in the spheres file too.
void expectSpheresOnLinksWithGeometry(const Exported& exported, const fs::path& urdf) {
  const auto model = urdf::parseURDF(readFile(urdf));
  ASSERT_NE(model, nullptr);
  const YAML::Node config = YAML::Load(exported.v2)["robot_cfg"]["kinematics"];
  const YAML::Node bare = YAML::Load(exported.spheres);
  ASSERT_EQ(bare.size(), 1u);
  ASSERT_EQ(bare["collision_spheres"].size(), config["collision_spheres"].size());
  for (const auto& entry : config["collision_spheres"]) {
    const std::string link = entry.first.Scalar();
    const auto urdf_link = model->getLink(link);
    ASSERT_NE(urdf_link, nullptr) << link;
    EXPECT_NE(urdf_link->collision, nullptr) << link << " has no collision geometry but got spheres";
    EXPECT_EQ(bare["collision_spheres"][link].size(), entry.second.size()) << link;
  }
}

// The XRDF converts, in both versions, into a robot config the loader takes; every c-space
// joint gets the default the file gives it (the converter pairs them by URDF order); the
// spheres are those of the cuRobo config, link for link.
void expectXrdfLoads(const Exported& exported, const fs::path& urdf) {
  for (const CuroboLoader loader : {CuroboLoader::V2, CuroboLoader::V07}) {
    const XrdfConversion c = convertXrdfLikeCurobo(exported.xrdf, "robot.xrdf", fs::absolute(urdf).string(), loader);
    ASSERT_TRUE(c.errors.empty()) << joined(c.errors);
    EXPECT_TRUE(curoboLoadErrors(c.robot_config, loader).empty()) << joined(curoboLoadErrors(c.robot_config, loader));
    const YAML::Node defaults = YAML::Load(exported.xrdf)["default_joint_positions"];
    for (const auto& [joint, value] : c.active_defaults) EXPECT_DOUBLE_EQ(value, defaults[joint].as<double>()) << joint;
    const YAML::Node converted = YAML::Load(c.robot_config)["robot_cfg"]["kinematics"]["collision_spheres"];
    const YAML::Node config = YAML::Load(exported.v2)["robot_cfg"]["kinematics"]["collision_spheres"];
    ASSERT_EQ(converted.size(), config.size());
    for (const auto& entry : config) EXPECT_EQ(converted[entry.first.Scalar()].size(), entry.second.size()) << entry.first.Scalar();
  }
}

TEST(CuroboExport, DemoLoadsInBothVersionsAndTheEmulationRejectsWhatCuroboRejects) {
  TempDir dir;
  const Exported exported = fitAndExport(demoUrdf(), dir.path());
  EXPECT_TRUE(curoboLoadErrors(exported.v2, CuroboLoader::V2).empty()) << joined(curoboLoadErrors(exported.v2, CuroboLoader::V2));
  EXPECT_TRUE(curoboLoadErrors(exported.v07, CuroboLoader::V07).empty())
      << joined(curoboLoadErrors(exported.v07, CuroboLoader::V07));
  expectSpheresOnLinksWithGeometry(exported, demoUrdf());
  // The two loaders take disjoint keys: each version's file fails the other loader.
  EXPECT_FALSE(curoboLoadErrors(exported.v2, CuroboLoader::V07).empty());
  EXPECT_FALSE(curoboLoadErrors(exported.v07, CuroboLoader::V2).empty());
  // What cuRobo trips on, one at a time.
  auto rejected = [&](const std::string& from, const std::string& to, const std::string& expected) {
    std::string text = exported.v2;
    replaceOnce(text, from, to);
    const auto errors = curoboLoadErrors(text, CuroboLoader::V2);
    EXPECT_NE(joined(errors).find(expected), std::string::npos) << from << " -> " << to << ":\n" << joined(errors);
  };
  rejected("collision_sphere_buffer: 0.0", "collision_sphere_buffer: 0", "not a float");
  rejected("self_collision_buffer:", "self_collision_bufferX:", "unexpected keyword");
  const std::string base = YAML::Load(exported.v2)["robot_cfg"]["kinematics"]["base_link"].Scalar();
  rejected("base_link: " + base, "base_link: left_link3", "not below base_link");
  rejected("max_acceleration: ", "max_acceleration: 15\n      old_max_acceleration: ", "unexpected keyword");
  rejected("joint_names: [left_joint1, ", "joint_names: [", "missing active tree joint left_joint1");
  // Without the buffer dicts cuRobo crashes on None.copy().
  std::string no_buffer = exported.v2;
  const size_t start = no_buffer.find("    self_collision_buffer:");
  const size_t end = no_buffer.find("    self_collision_ignore:");
  ASSERT_NE(start, std::string::npos);
  no_buffer.erase(start, end - start);
  EXPECT_NE(joined(curoboLoadErrors(no_buffer, CuroboLoader::V2)).find("self_collision_buffer must be a dict"), std::string::npos);

  // The XRDF: it converts and loads, and the converter emulation rejects what cuRobo's does.
  expectXrdfLoads(exported, demoUrdf());
  const std::string urdf = fs::absolute(demoUrdf()).string();
  auto xrdfRejected = [&](const std::string& from, const std::string& to, const std::string& expected) {
    std::string text = exported.xrdf;
    replaceOnce(text, from, to);
    const auto c = convertXrdfLikeCurobo(text, "robot.xrdf", urdf, CuroboLoader::V2);
    EXPECT_NE(joined(c.errors).find(expected), std::string::npos) << from << " -> " << to << ":\n" << joined(c.errors);
  };
  xrdfRejected("format_version: 1.0", "format_version: \"1.0\"", "must be a number");
  xrdfRejected("format: xrdf", "format: urdf", "format is not xrdf");
  xrdfRejected("default_joint_positions:", "default_positions:", "default_joint_positions key not found");
  xrdfRejected("tool_frames:", "tool_framez:", "tool_frames key not found");
  xrdfRejected("  ignore:", "  ignorez:", "ignore key not found");
  EXPECT_NE(joined(convertXrdfLikeCurobo(exported.xrdf, "robot.yml", urdf, CuroboLoader::V2).errors).find("does not end in .xrdf"),
            std::string::npos);
  // A c-space out of the URDF's joint order converts without an error, with the defaults on
  // the wrong joints: the exporter writes file order, and this is why.
  const YAML::Node x = YAML::Load(exported.xrdf);
  std::vector<std::string> names = x["cspace"]["joint_names"].as<std::vector<std::string>>();
  ASSERT_GE(names.size(), 2u);
  std::string reordered = exported.xrdf;
  std::string joined_names, swapped_names;
  for (size_t i = 0; i < names.size(); ++i) joined_names += (i ? ", " : "") + names[i];
  std::swap(names[0], names[1]);
  for (size_t i = 0; i < names.size(); ++i) swapped_names += (i ? ", " : "") + names[i];
  replaceOnce(reordered, "joint_names: [" + joined_names + "]", "joint_names: [" + swapped_names + "]");
  std::string with_defaults = reordered;
  replaceOnce(with_defaults, "  " + names[1] + ": ", "  " + names[1] + ": 0.25 #");
  const XrdfConversion shifted = convertXrdfLikeCurobo(with_defaults, "robot.xrdf", urdf, CuroboLoader::V2);
  ASSERT_TRUE(shifted.errors.empty()) << joined(shifted.errors);
  EXPECT_EQ(shifted.active_defaults[0].first, names[0]);
  EXPECT_DOUBLE_EQ(shifted.active_defaults[0].second, 0.25);  // names[1]'s default, on names[0]

  // import and compare read the XRDF back: the same spheres as the cuRobo spheres file.
  TempDir back;
  const CliResult imported = runCli({"import", "--format", "xrdf", exported.xrdf_file.string(), "--urdf", demoUrdf().string(),
                                     "--out", (back.path() / "cp.yaml").string()},
                                    back.path() / "import");
  EXPECT_EQ(imported.exit_code, 0) << imported.stderr_text;
  std::string tables[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path file = k == 0 ? exported.xrdf_file : dir.path() / "spheres.yml";
    const CliResult compared = runCli({"compare", "--urdf", demoUrdf().string(), "--spheres", file.string(), "--format",
                                       k == 0 ? "xrdf" : "curobo", "--threads", "1"},
                                      back.path() / ("compare" + std::to_string(k)));
    EXPECT_EQ(compared.exit_code, 0) << compared.stderr_text;
    tables[k] = compared.stdout_text.substr(compared.stdout_text.find('\n'));
  }
  EXPECT_EQ(tables[0], tables[1]);
}

Exported expectRobotLoads(const fs::path& urdf, const fs::path& dir) {
  const Exported exported = fitAndExport(urdf, dir);
  expectXrdfLoads(exported, urdf);
  EXPECT_TRUE(curoboLoadErrors(exported.v2, CuroboLoader::V2).empty()) << joined(curoboLoadErrors(exported.v2, CuroboLoader::V2));
  EXPECT_TRUE(curoboLoadErrors(exported.v07, CuroboLoader::V07).empty())
      << joined(curoboLoadErrors(exported.v07, CuroboLoader::V07));
  expectSpheresOnLinksWithGeometry(exported, urdf);
  return exported;
}

TEST(CuroboExport, PandaLoadsWithItsHandOnItsOwnLink) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  TempDir dir;
  const Exported exported = expectRobotLoads(urdf, dir.path());
  const YAML::Node k = YAML::Load(exported.v2)["robot_cfg"]["kinematics"];
  EXPECT_EQ(k["base_link"].Scalar(), "panda_link0");  // base_link (the URDF root) has no geometry of its own
  EXPECT_TRUE(k["collision_spheres"]["panda_hand"]) << exported.v2.substr(0, 1500);
  EXPECT_TRUE(k["lock_joints"]["panda_finger_joint1"]);
  EXPECT_TRUE(k["self_collision_ignore"]["panda_hand"]);
}

TEST(CuroboExport, DualUr10eLoads) {
  SG_REQUIRE_ROBOT_FILE(urdf, "dual_ur10e/dual_ur10e.urdf");
  TempDir dir;
  expectRobotLoads(urdf, dir.path());
}

// cuRobo's own files, in both shapes: the shipped robot config, and a bare spheres file
// made from it (top-level collision_spheres). import takes both, compare measures the same.
void expectBothShapesRead(const fs::path& urdf, const fs::path& shipped) {
  TempDir dir;
  YAML::Emitter bare;
  bare << YAML::BeginMap << YAML::Key << "collision_spheres" << YAML::Value
       << YAML::Load(readFile(shipped))["robot_cfg"]["kinematics"]["collision_spheres"] << YAML::EndMap;
  writeFileAtomically(dir.path() / "bare.yml", std::string(bare.c_str()) + "\n");
  std::string tables[2];
  int k = 0;
  for (const fs::path& file : {shipped, dir.path() / "bare.yml"}) {
    const CliResult imported = runCli({"import", "--format", "curobo", file.string(), "--urdf", urdf.string(), "--out",
                                       (dir.path() / ("cp" + std::to_string(k) + ".yaml")).string()},
                                      dir.path() / ("import" + std::to_string(k)));
    EXPECT_EQ(imported.exit_code, 0) << file << ": " << imported.stderr_text;
    const CliResult compared = runCli({"compare", "--urdf", urdf.string(), "--spheres", file.string(), "--format", "curobo",
                                       "--threads", "1"},
                                      dir.path() / ("compare" + std::to_string(k)));
    EXPECT_EQ(compared.exit_code, 0) << file << ": " << compared.stderr_text;
    tables[k] = compared.stdout_text.substr(compared.stdout_text.find('\n'));  // past "theirs: <file>"
    ++k;
  }
  EXPECT_EQ(tables[0], tables[1]);
  EXPECT_NE(tables[0].find("total"), std::string::npos) << tables[0];
}

TEST(CuroboFiles, ShippedFrankaInBothShapes) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  SG_REQUIRE_ROBOT_FILE(shipped, "panda/curobo_franka.yml");
  expectBothShapesRead(urdf, shipped);
}

TEST(CuroboFiles, ShippedDualUr10eInBothShapes) {
  SG_REQUIRE_ROBOT_FILE(urdf, "dual_ur10e/dual_ur10e.urdf");
  SG_REQUIRE_ROBOT_FILE(shipped, "dual_ur10e/curobo_dual_ur10e.yml");
  expectBothShapesRead(urdf, shipped);
}

}  // namespace
}  // namespace sg::test
