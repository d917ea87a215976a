// The bad-input table: every kind of broken input the tool is fed, one row each, through the
// real `sphereguard` binary. Each row must fail with its class's exit code (README "Errors"),
// a single stderr line "sphereguard: error: ..." naming the file and the element, and no
// output file at all.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "reliability/cli_runner.h"
#include "support/test_support.h"

namespace sg::test {
namespace {

namespace fs = std::filesystem;

// ---- the small two-arm robot every robot row starts from ---------------------------------

// torso (box) with two 2-link arms of cylinders at y = ±0.3, and a pan link without geometry.
// `left_link1_collision` replaces the first left link's <collision> (a mesh, a bad primitive).
std::string robotUrdf(const std::string& left_link1_collision =
                          "<collision><origin xyz=\"0 0 0.1\"/><geometry><cylinder radius=\"0.04\" length=\"0.2\"/>"
                          "</geometry></collision>") {
  std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"rel\">\n"
                     "  <link name=\"torso\"><collision><geometry><box size=\"0.2 0.3 0.4\"/></geometry></collision></link>\n"
                     "  <link name=\"camera\"/>\n"
                     "  <joint name=\"camera_pan\" type=\"revolute\"><parent link=\"torso\"/><child link=\"camera\"/>"
                     "<origin xyz=\"0 0 0.3\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>\n";
  for (const std::string side : {"left", "right"}) {
    const std::string y = side == "left" ? "0.3" : "-0.3";
    std::string parent = "torso";
    for (int i = 1; i <= 2; ++i) {
      const std::string link = side + "_link" + std::to_string(i);
      const std::string collision = side == "left" && i == 1 ? left_link1_collision
                                                             : "<collision><origin xyz=\"0 0 0.1\"/><geometry><cylinder "
                                                               "radius=\"0.04\" length=\"0.2\"/></geometry></collision>";
      urdf += "  <link name=\"" + link + "\">" + collision + "</link>\n";
      urdf += "  <joint name=\"" + link + "_joint\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + link +
              "\"/><origin xyz=\"0 " + (i == 1 ? y : "0") + " 0.2\"/><axis xyz=\"" + (i == 2 ? "0 1 0" : "0 0 1") +
              "\"/><limit lower=\"-2\" upper=\"2\" velocity=\"1\" effort=\"1\"/></joint>\n";
      parent = link;
    }
  }
  return urdf + "</robot>\n";
}

std::string meshCollision(const std::string& file) {
  return "<collision><geometry><mesh filename=\"meshes/" + file + "\"/></geometry></collision>";
}

const char* const kRobotConfig =
    "robot: rel\n"
    "arms:\n"
    "  left: {base: torso, tip: left_link2}\n"
    "  right: {base: torso, tip: right_link2}\n"
    "fit: {spheres_per_link: 1, seed: 1}\n";

std::string configWith(const std::string& from, const std::string& to) {
  std::string text = kRobotConfig;
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("configWith: '" + from + "' not in the base config");
  return text.replace(at, from.size(), to);
}

// ---- mesh files --------------------------------------------------------------------------

std::string binaryStl(const std::vector<std::array<float, 9>>& triangles, uint32_t claimed_count) {
  std::string bytes(80, ' ');
  bytes.append(reinterpret_cast<const char*>(&claimed_count), 4);
  for (const auto& t : triangles) {
    const float normal[3] = {0, 0, 0};
    bytes.append(reinterpret_cast<const char*>(normal), sizeof normal);
    bytes.append(reinterpret_cast<const char*>(t.data()), 9 * sizeof(float));
    bytes.append(2, '\0');
  }
  return bytes;
}

const std::array<float, 9> kTriangle{0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0};

// A valid Collada document whose scene holds a node but no geometry at all.
const char* const kColladaWithoutGeometry = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_visual_scenes><visual_scene id="s"><node id="n" name="n"/></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";

// Two copies of one triangle facing away from each other: every edge is used twice, in
// opposite directions (a closed surface by topology), and it encloses nothing.
const char* const kFlatClosedStl =
    "solid flat\n"
    "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0.1 0\nendloop\nendfacet\n"
    "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 0.1 0\nvertex 0.1 0 0\nendloop\nendfacet\n"
    "endsolid flat\n";

// ---- control-point YAML --------------------------------------------------------------------

std::string malformedControlYaml(const std::string& name) {
  return readFile(sourceDir() / "tests/config/malformed" / (name + ".yaml"));
}

// valid_minimal.yaml made to claim it was built from robot.urdf, with a hash that cannot match.
std::string controlYamlForAnotherUrdf() {
  std::string text = readFile(sourceDir() / "tests/config/valid_minimal.yaml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::logic_error("valid_minimal.yaml has no '" + from + "'");
    text.replace(at, from.size(), to);
  };
  replace("urdf: tiny.urdf", "urdf: robot.urdf");
  replace("source_hash: \"\"", "source_hash: \"sha256:" + std::string(64, 'a') + "\"");
  replace("source_files: []", "source_files: [robot.urdf]");
  return text;
}

// ---- the table -----------------------------------------------------------------------------

struct Row {
  std::string name;
  std::map<std::string, std::string> files;  // relative path in the TempDir → contents
  std::vector<std::string> args;             // "{dir}" stands for the TempDir
  ErrorKind kind;
  std::vector<std::string> message;          // substrings of the one stderr line (file, element, what)
  std::string output = "out";                // must not exist afterwards (relative to the TempDir)
};

// gtest prints a failing row by its name, not as bytes.
void PrintTo(const Row& row, std::ostream* os) { *os << row.name; }

std::vector<std::string> fitArgs() {
  return {"fit", "--urdf", "{dir}/robot.urdf", "--config", "{dir}/robot.yaml", "--out", "{dir}/out", "--threads", "1"};
}

Row fitRow(std::string name, std::string urdf, std::string config, ErrorKind kind, std::vector<std::string> message,
           std::map<std::string, std::string> extra_files = {}) {
  Row row{std::move(name), std::move(extra_files), fitArgs(), kind, std::move(message)};
  row.files["robot.urdf"] = std::move(urdf);
  row.files["robot.yaml"] = std::move(config);
  return row;
}

Row meshRow(std::string name, const std::string& mesh_file, const std::string* contents, ErrorKind kind,
            std::vector<std::string> message) {
  std::map<std::string, std::string> files;
  if (contents != nullptr) files["meshes/" + mesh_file] = *contents;
  message.insert(message.begin(), {"robot.urdf", "link 'left_link1' collision[0]", mesh_file});
  return fitRow(std::move(name), robotUrdf(meshCollision(mesh_file)), kRobotConfig, kind, std::move(message), files);
}

Row controlYamlRow(std::string name, std::string yaml, std::vector<std::string> message) {
  Row row{std::move(name), {{"control_points.yaml", std::move(yaml)}},
          {"export", "--spheres", "{dir}/control_points.yaml", "--format", "curobo", "--out", "{dir}/out/curobo.yml"},
          ErrorKind::ControlYaml, std::move(message)};
  row.message.insert(row.message.begin(), "control_points.yaml");
  return row;
}

std::vector<Row> badInputs() {
  std::vector<Row> rows;
  const std::string base_urdf = robotUrdf();

  // URDF: malformed XML, joint loops, two roots, dangling references.
  rows.push_back(fitRow("UrdfMalformedXml", "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n", kRobotConfig,
                        ErrorKind::Urdf, {"robot.urdf", "line", "malformed XML"}));
  rows.push_back(fitRow("UrdfJointLoop",
                        "<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
                        "<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"
                        "<joint name=\"bc\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>"
                        "<joint name=\"ca\" type=\"fixed\"><parent link=\"c\"/><child link=\"a\"/></joint></robot>",
                        kRobotConfig, ErrorKind::Urdf, {"robot.urdf", "joint", "joint loop"}));
  rows.push_back(fitRow("UrdfLinkWithTwoParents",
                        "<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
                        "<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"
                        "<joint name=\"cb\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint></robot>",
                        kRobotConfig, ErrorKind::Urdf, {"robot.urdf", "joint 'cb'", "already has parent joint 'ab'"}));
  rows.push_back(fitRow("UrdfTwoRoots", "<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/></robot>", kRobotConfig,
                        ErrorKind::Urdf, {"robot.urdf", "link 'b'", "two roots"}));
  rows.push_back(fitRow("UrdfJointToUndefinedLink",
                        "<robot name=\"x\"><link name=\"a\"/><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/>"
                        "<child link=\"ghost\"/></joint></robot>",
                        kRobotConfig, ErrorKind::Urdf, {"robot.urdf", "joint 'j'", "'ghost' is not defined"}));
  rows.push_back(fitRow("UrdfRevoluteWithoutLimit",
                        "<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\">"
                        "<parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint></robot>",
                        kRobotConfig, ErrorKind::Urdf, {"robot.urdf", "joint 'j'", "needs <limit"}));

  // Mesh files: missing, unsupported, corrupt, NaN.
  const std::string truncated_stl = binaryStl({kTriangle}, 12);  // claims 12 facets, holds 1
  const std::string empty;
  const std::string broken_dae = "<?xml version=\"1.0\"?>\n<COLLADA version=\"1.4.1\"><library_geometries><geometry";
  const std::string dae_without_geometry = kColladaWithoutGeometry;
  const std::string nan_stl = binaryStl({{0, 0, 0, 0.1f, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0.1f, 0}}, 1);
  const std::string point_cloud = "0 0 0\n1 0 0\n0 1 0\n";
  rows.push_back(meshRow("MeshFileMissing", "part.stl", nullptr, ErrorKind::Mesh, {"does not exist"}));
  rows.push_back(meshRow("MeshFormatUnsupported", "part.xyz", &point_cloud, ErrorKind::Mesh, {"unsupported format"}));
  rows.push_back(meshRow("MeshStlTruncated", "part.stl", &truncated_stl, ErrorKind::Mesh, {"cannot be read"}));
  rows.push_back(meshRow("MeshObjEmpty", "part.obj", &empty, ErrorKind::Mesh, {"part.obj"}));
  rows.push_back(meshRow("MeshDaeCorrupt", "part.dae", &broken_dae, ErrorKind::Mesh, {"cannot be read"}));
  rows.push_back(meshRow("MeshDaeWithoutGeometry", "part.dae", &dae_without_geometry, ErrorKind::Mesh, {"no triangles"}));
  rows.push_back(meshRow("MeshNanVertices", "part.stl", &nan_stl, ErrorKind::Mesh, {"non-finite"}));
  rows.push_back(fitRow("MeshZeroScale",
                        robotUrdf("<collision><geometry><mesh filename=\"meshes/part.stl\" scale=\"0 1 1\"/></geometry>"
                                  "</collision>"),
                        kRobotConfig, ErrorKind::Mesh, {"robot.urdf", "link 'left_link1' collision[0]", "scale"},
                        {{"meshes/part.stl", kFlatClosedStl}}));

  // Geometry that is there but cannot be covered, or that is not there at all.
  const std::string flat_closed = kFlatClosedStl;
  const std::string open_quad = "v 0 0 0\nv 0.1 0 0\nv 0.1 0.1 0\nv 0 0.1 0\nf 1 2 3 4\n";
  rows.push_back(fitRow("GeometryZeroVolumeClosedMesh", robotUrdf(meshCollision("part.stl")), kRobotConfig,
                        ErrorKind::Geometry, {"robot.urdf", "link 'left_link1' collision geometry (part.stl)", "mesh"},
                        {{"meshes/part.stl", flat_closed}}));
  rows.push_back(fitRow("GeometryNonClosedFlatMesh", robotUrdf(meshCollision("part.obj")), kRobotConfig,
                        ErrorKind::Geometry, {"robot.urdf", "link 'left_link1' collision geometry (part.obj)", "flat"},
                        {{"meshes/part.obj", open_quad}}));
  rows.push_back(fitRow("GeometryBoxOfZeroSize",
                        robotUrdf("<collision><geometry><box size=\"0 0.1 0.1\"/></geometry></collision>"), kRobotConfig,
                        ErrorKind::Geometry, {"robot.urdf", "link 'left_link1' collision[0]", "box size must be positive"}));
  // urdfdom drops a <collision> whose origin it cannot parse; sphereguard names it instead of
  // fitting the link without it (or, with nothing left, not at all).
  rows.push_back(fitRow("GeometryNanCollisionOrigin",
                        robotUrdf("<collision><origin xyz=\"nan 0 0.1\"/><geometry><cylinder radius=\"0.04\" "
                                  "length=\"0.2\"/></geometry></collision>"),
                        kRobotConfig, ErrorKind::Geometry,
                        {"robot.urdf", "link 'left_link1' collision[0] (line", "origin xyz 'nan 0 0.1' is not finite"}));
  rows.push_back(fitRow("GeometryInfCollisionRpy",
                        robotUrdf("<collision><origin xyz=\"0 0 0.1\" rpy=\"0 inf 0\"/><geometry><cylinder "
                                  "radius=\"0.04\" length=\"0.2\"/></geometry></collision>"),
                        kRobotConfig, ErrorKind::Geometry, {"robot.urdf", "link 'left_link1' collision[0]", "rpy", "not finite"}));
  rows.push_back(fitRow("RobotConfigLinkBothFittedAndExcluded", base_urdf,
                        kRobotConfig + std::string("body_links: [torso]\nexclude_links: [torso]\n"), ErrorKind::RobotConfig,
                        {"robot.yaml", "exclude_links", "'torso' is also in body_links"}));
  rows.push_back(fitRow("GeometryLinkWithout", base_urdf, kRobotConfig + std::string("body_links: [camera]\n"),
                        ErrorKind::Geometry, {"robot.urdf", "link 'camera'", "no collision geometry", "robot.yaml"}));

  // Arms: base or tip missing, not a chain.
  rows.push_back(fitRow("ArmBaseMissing", base_urdf, configWith("left: {base: torso", "left: {base: pelvis"), ErrorKind::Arm,
                        {"robot.yaml", "arms.left.base", "no link 'pelvis'", "robot.urdf"}));
  rows.push_back(fitRow("ArmTipMissing", base_urdf, configWith("tip: right_link2", "tip: right_link9"), ErrorKind::Arm,
                        {"robot.yaml", "arms.right.tip", "no link 'right_link9'"}));
  rows.push_back(fitRow("ArmNotAChain", base_urdf, configWith("left: {base: torso, tip: left_link2}",
                                                              "left: {base: right_link1, tip: left_link2}"),
                        ErrorKind::Arm, {"robot.yaml", "arms.left", "does not descend from base link 'right_link1'"}));
  rows.push_back(fitRow("ArmWithoutMovableJoint", base_urdf, configWith("tip: left_link2", "tip: torso"), ErrorKind::Arm,
                        {"robot.yaml", "arms.left", "no movable joint"}));

  // Robot config: unknown keys, bad values.
  rows.push_back(fitRow("RobotConfigUnknownKey", base_urdf, kRobotConfig + std::string("colour: red\n"),
                        ErrorKind::RobotConfig, {"robot.yaml", "colour", "unknown key"}));
  rows.push_back(fitRow("RobotConfigNegativeBudget", base_urdf, configWith("spheres_per_link: 1", "spheres_per_link: -3"),
                        ErrorKind::RobotConfig, {"robot.yaml", "fit.spheres_per_link", "positive integer"}));
  rows.push_back(fitRow("RobotConfigNotANumber", base_urdf, kRobotConfig + std::string("repulsion_threshold: wide\n"),
                        ErrorKind::RobotConfig, {"robot.yaml", "repulsion_threshold", "must be a number"}));
  rows.push_back(fitRow("RobotConfigNanMargin", base_urdf, kRobotConfig + std::string("margin: .nan\n"),
                        ErrorKind::RobotConfig, {"robot.yaml", "margin", "finite"}));
  rows.push_back(fitRow("RobotConfigUnknownYieldRule", base_urdf, kRobotConfig + std::string("controller: {yield_rule: politest}\n"),
                        ErrorKind::RobotConfig, {"robot.yaml", "controller.yield_rule", "unknown yield rule 'politest'"}));
  rows.push_back(fitRow("RobotConfigInvalidYaml", base_urdf, kRobotConfig + std::string("arms: [unclosed\n"),
                        ErrorKind::RobotConfig, {"robot.yaml", "line", "invalid YAML"}));

  // Control-point YAML: version, keys, radii, joint counts, syntax; and another URDF's file.
  rows.push_back(controlYamlRow("ControlYamlWrongVersion", malformedControlYaml("wrong_version"),
                                {"line 3", "version", "unsupported version 2"}));
  rows.push_back(controlYamlRow("ControlYamlUnknownKey", malformedControlYaml("unknown_key"), {"arms.left.gain", "unknown key"}));
  rows.push_back(controlYamlRow("ControlYamlNanRadius", malformedControlYaml("nan_radius"),
                                {"arms.left.spheres[1].radius", "NaN"}));
  rows.push_back(controlYamlRow("ControlYamlNegativeRadius", malformedControlYaml("negative_radius"),
                                {"arms.left.spheres[2].radius", "must be > 0"}));
  rows.push_back(controlYamlRow("ControlYamlJointCountMismatch", malformedControlYaml("joint_count_mismatch"),
                                {"arms.left.max_velocity", "has 2 entries but must have 3"}));
  rows.push_back(controlYamlRow("ControlYamlJointsVsDof", malformedControlYaml("joints_vs_dof"),
                                {"arms.left.joints", "has 3 entries but must have 4"}));
  rows.push_back(controlYamlRow("ControlYamlYieldArmNotAnArm", malformedControlYaml("yield_arm_not_an_arm"),
                                {"line 54", "controller.yield_arm", "'right' is not an arm"}));
  rows.push_back(controlYamlRow("ControlYamlSyntaxError", malformedControlYaml("syntax_error"), {"(syntax)", "malformed YAML"}));
  {
    Row row{"ControlYamlForAnotherUrdf",
            {{"control_points.yaml", controlYamlForAnotherUrdf()}, {"robot.urdf", base_urdf}},
            {"export", "--spheres", "{dir}/control_points.yaml", "--urdf", "{dir}/robot.urdf", "--strict-hash", "--format",
             "curobo", "--out", "{dir}/out/curobo.yml"},
            ErrorKind::HashMismatch,
            {"robot.urdf", "source_hash", "mismatch"}};
    rows.push_back(std::move(row));
  }

  // The command line and the file system.
  {
    Row row = fitRow("UsageTwoBudgets", base_urdf, kRobotConfig, ErrorKind::Usage, {"sphere budget", "--tolerance"});
    row.args.insert(row.args.end(), {"--spheres-per-arm", "4", "--tolerance", "0.3"});
    rows.push_back(std::move(row));
  }
  {
    Row row{"IoOutputFolderIsAFile",
            {{"control_points.yaml", readFile(sourceDir() / "tests/config/valid_minimal.yaml")}, {"out", "a file"}},
            {"export", "--spheres", "{dir}/control_points.yaml", "--format", "ours", "--out", "{dir}/out/sub/control_points.yaml"},
            ErrorKind::Io,
            {"out/sub", "cannot create folder"},
            "out/sub"};
    rows.push_back(std::move(row));
  }
  return rows;
}

// The exit codes as the README documents them: the CLI's contract, written out here rather
// than taken from cli/exit_codes.cpp, so that a changed code fails this test.
int documentedExitCode(ErrorKind kind) {
  static const std::map<ErrorKind, int> codes{
      {ErrorKind::Usage, 2},        {ErrorKind::Urdf, 3},       {ErrorKind::Mesh, 4},
      {ErrorKind::Geometry, 5},     {ErrorKind::Arm, 6},        {ErrorKind::RobotConfig, 7},
      {ErrorKind::ControlYaml, 8},  {ErrorKind::HashMismatch, 9}, {ErrorKind::Io, 10},
      {ErrorKind::Fit, 11},         {ErrorKind::Validation, 12}, {ErrorKind::Internal, 70}};
  return codes.at(kind);
}

class BadInput : public ::testing::TestWithParam<Row> {};

TEST_P(BadInput, OneLineNamedErrorItsExitCodeAndNoOutput) {
  const Row& row = GetParam();
  TempDir dir;
  for (const auto& [relative, contents] : row.files) writeFileAtomically(dir.path() / relative, contents);
  std::vector<std::string> args;
  for (std::string arg : row.args) {
    for (auto at = arg.find("{dir}"); at != std::string::npos; at = arg.find("{dir}"))
      arg.replace(at, 5, dir.path().string());
    args.push_back(arg);
  }
  const CliResult result = runCli(args, dir.path() / "run");
  const std::string& err = result.stderr_text;

  EXPECT_EQ(result.exit_code, documentedExitCode(row.kind))
      << "expected exit code of '" << errorKindName(row.kind) << "'\nstderr: " << err << "\nstdout: " << result.stdout_text;
  const std::string prefix = "sphereguard: error: ";
  EXPECT_EQ(err.rfind(prefix, 0), 0u) << err;
  ASSERT_FALSE(err.empty());
  EXPECT_EQ(err.find('\n'), err.size() - 1) << "not one line:\n" << err;
  for (const auto& part : row.message) EXPECT_NE(err.find(part), std::string::npos) << "'" << part << "' not in: " << err;
  EXPECT_FALSE(fs::exists(dir.path() / row.output)) << row.output << " was written";
  // Not even a temporary file of an output (they would be dotfiles in the output folder).
  for (const auto& entry : fs::recursive_directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(badInputs()),
                         [](const ::testing::TestParamInfo<Row>& info) { return info.param.name; });

TEST(ExitCodes, HelpListsTheDocumentedCodeOfEveryKind) {
  TempDir dir;
  const CliResult result = runCli({"--help"}, dir.path() / "help");  // logs inside the folder it removes
  EXPECT_EQ(result.exit_code, 0);
  for (const ErrorKind kind : allErrorKinds()) {
    const std::string code = std::to_string(documentedExitCode(kind));
    const std::string line = "  " + code + std::string(code.size() < 2 ? 2 : 1, ' ') + std::string(errorKindName(kind)) + "\n";
    EXPECT_NE(result.stdout_text.find(line), std::string::npos) << "no line '" << line << "' in:\n" << result.stdout_text;
  }
}

TEST(BadInputTable, HasARowForEveryClassAndAtLeast25Rows) {
  const auto rows = badInputs();
  EXPECT_GE(rows.size(), 25u);
  for (ErrorKind kind : {ErrorKind::Usage, ErrorKind::Urdf, ErrorKind::Mesh, ErrorKind::Geometry, ErrorKind::Arm,
                         ErrorKind::RobotConfig, ErrorKind::ControlYaml, ErrorKind::HashMismatch, ErrorKind::Io}) {
    bool found = false;
    for (const auto& row : rows) found = found || row.kind == kind;
    EXPECT_TRUE(found) << "no row for " << errorKindName(kind);
  }
}

}  // namespace
}  // namespace sg::test
