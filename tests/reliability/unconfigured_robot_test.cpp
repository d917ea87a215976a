// A robot nobody configured (issue 16), through the real binary the way a newcomer runs it:
// `fit --urdf X --out D`, then every other command from D/spheres.yaml alone — the spheres
// file records its URDF (relative to itself, with its hash) and the arms fit used.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "sphereguard/common/atomic_file.h"
#include "reliability/cli_runner.h"
#include "support/test_support.h"

namespace sg::test {
namespace {

namespace fs = std::filesystem;

void expectRuns(const std::vector<std::string>& args, const fs::path& log, const std::string& what) {
  const CliResult r = runCli(args, log);
  EXPECT_EQ(r.exit_code, 0) << what << "\nstdout: " << r.stdout_text << "\nstderr: " << r.stderr_text;
}

TEST(UnconfiguredRobot, FitThenEveryCommandFromTheSpheresFileAlone) {
  TempDir dir;
  const fs::path out = dir.path() / "D";
  expectRuns({"fit", "--urdf", demoUrdf().string(), "--out", out.string(), "--no-report", "--spheres-per-arm", "6"},
             dir.path() / "fit", "fit");
  const std::string spheres = (out / "spheres.yaml").string();
  const std::string text = readFile(spheres);
  // The record: the URDF relative to the spheres file, its hash, the arms as fit named them.
  const std::string relative = fs::relative(demoUrdf(), out).generic_string();
  EXPECT_NE(text.find("  urdf: \"" + relative + "\""), std::string::npos) << text.substr(0, 800);
  EXPECT_NE(text.find("  urdf_sha256: \""), std::string::npos);
  EXPECT_NE(text.find("{name: \"left\", base: \"torso\", tip: \"left_link7\", tool: \"left_tool\"}"), std::string::npos)
      << text.substr(0, 800);
  EXPECT_NE(text.find("body_links: [\"base\"]"), std::string::npos) << text.substr(0, 800);

  expectRuns({"export", "--spheres", spheres, "--format", "curobo", "--out", (dir.path() / "curobo.yml").string()},
             dir.path() / "export_curobo", "export --format curobo (issue 4's command line)");
  const fs::path control = dir.path() / "elsewhere" / "control_points.yaml";
  fs::create_directories(control.parent_path());
  expectRuns({"export", "--spheres", spheres, "--out", control.string()}, dir.path() / "export_ours", "export ours");
  // The control-point YAML records the URDF relative to itself, so it works from anywhere.
  EXPECT_NE(readFile(control).find("urdf: " + fs::relative(demoUrdf(), control.parent_path()).generic_string()),
            std::string::npos);
  const CliResult validate = runCli({"validate", "--spheres", control.string(), "--batch", "2", "--duration", "4",
                                     "--no-report", "--no-sequential-check", "--threads", "1"},
                                    dir.path() / "validate");
  EXPECT_EQ(validate.exit_code, 0) << validate.stdout_text << validate.stderr_text;
  EXPECT_NE(validate.stdout_text.find("home pose: "), std::string::npos) << validate.stdout_text;
  expectRuns({"validate", "--spheres", spheres, "--batch", "1", "--duration", "3", "--no-report", "--no-sequential-check",
              "--threads", "1"},
             dir.path() / "validate_fit", "validate from fit's spheres.yaml");
  expectRuns({"sim", "--spheres", spheres, "--scenario", "same_target", "--duration", "3"}, dir.path() / "sim", "sim");
  expectRuns({"audit", "--spheres", control.string(), "--configurations", "20"}, dir.path() / "audit", "audit");
  expectRuns({"report", "--spheres", spheres, "--out", (dir.path() / "R").string(), "--threads", "1"},
             dir.path() / "report", "report");
  EXPECT_TRUE(fs::exists(dir.path() / "R" / "report" / "index.html"));
}

// Outputs named without a folder go to the working folder, as in any command-line tool; the
// paths they record are relative to it (these once failed: "cannot make absolute path").
TEST(UnconfiguredRobot, OutputsInTheWorkingFolder) {
  TempDir dir;
  const fs::path work = dir.path() / "work";
  fs::create_directories(work);
  const CliResult init = runCli({"init", demoUrdf().string(), "--out", "robot.yaml"}, dir.path() / "init", work);
  ASSERT_EQ(init.exit_code, 0) << init.stderr_text;
  EXPECT_NE(readFile(work / "robot.yaml").find("urdf: " + fs::relative(demoUrdf(), work).generic_string() + "\n"),
            std::string::npos);
  const CliResult fit = runCli({"fit", "--urdf", demoUrdf().string(), "--config", "robot.yaml", "--out", "D", "--no-report",
                                "--spheres-per-arm", "4"},
                               dir.path() / "fit", work);
  ASSERT_EQ(fit.exit_code, 0) << fit.stderr_text;
  const CliResult exported =
      runCli({"export", "--spheres", "D/spheres.yaml", "--out", "control_points.yaml"}, dir.path() / "export", work);
  ASSERT_EQ(exported.exit_code, 0) << exported.stderr_text;
  const std::string control = readFile(work / "control_points.yaml");
  EXPECT_NE(control.find("urdf: " + fs::relative(demoUrdf(), work).generic_string() + "\n"), std::string::npos)
      << control.substr(0, 400);
  EXPECT_NE(control.find("robot_config: robot.yaml\n"), std::string::npos) << control.substr(0, 400);
  const CliResult tuned = runCli({"tune", "--spheres", "control_points.yaml", "--out", "tuned.yaml", "--batch", "1",
                                  "--holdout-batch", "0", "--evaluations", "1", "--duration", "3", "--no-report",
                                  "--threads", "1"},
                                 dir.path() / "tune", work);
  EXPECT_EQ(tuned.exit_code, 0) << tuned.stderr_text;
  EXPECT_TRUE(fs::exists(work / "tuned.yaml"));
}

TEST(UnconfiguredRobot, AMovedUrdfIsNamedAndAFlagStillOverrides) {
  TempDir dir;
  const fs::path robot = dir.path() / "robot";
  fs::copy(demoUrdf().parent_path(), robot, fs::copy_options::recursive);
  const fs::path urdf = robot / demoUrdf().filename();
  const fs::path out = dir.path() / "D";
  expectRuns({"fit", "--urdf", urdf.string(), "--out", out.string(), "--no-report", "--spheres-per-arm", "4"},
             dir.path() / "fit", "fit");
  fs::rename(robot, dir.path() / "moved");
  const CliResult missing = runCli({"export", "--spheres", (out / "spheres.yaml").string(), "--format", "curobo", "--out",
                                    (dir.path() / "c.yml").string()},
                                   dir.path() / "missing");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.stderr_text.find("records " + urdf.lexically_normal().string() + ", which is not there"), std::string::npos)
      << missing.stderr_text;
  EXPECT_FALSE(fs::exists(dir.path() / "c.yml"));
  expectRuns({"export", "--spheres", (out / "spheres.yaml").string(), "--format", "curobo", "--out",
              (dir.path() / "c.yml").string(), "--urdf", (dir.path() / "moved" / demoUrdf().filename()).string()},
             dir.path() / "override", "export with --urdf");
}

// `init` writes a config that the other commands take as it is: arms, tools, body links and
// a home pose; a second init refuses to overwrite it without --force.
TEST(UnconfiguredRobot, InitWritesAConfigThatFitAndInspectAccept) {
  TempDir dir;
  const fs::path config = dir.path() / "configs" / "demo.yaml";
  fs::create_directories(config.parent_path());
  expectRuns({"init", demoUrdf().string(), "--out", config.string()}, dir.path() / "init", "init");
  const std::string text = readFile(config);
  EXPECT_NE(text.find("  left: {base: torso, tip: left_link7, tool: left_tool}"), std::string::npos) << text;
  EXPECT_NE(text.find("  right: {base: torso, tip: right_link7, tool: right_tool}"), std::string::npos) << text;
  EXPECT_NE(text.find("body_links: [base]"), std::string::npos) << text;
  EXPECT_NE(text.find("urdf: " + fs::relative(demoUrdf(), config.parent_path()).generic_string()), std::string::npos);
  EXPECT_NE(text.find("simulation:\n  home:\n    left: ["), std::string::npos) << text;
  const CliResult again = runCli({"init", demoUrdf().string(), "--out", config.string()}, dir.path() / "again");
  EXPECT_EQ(again.exit_code, 2) << again.stderr_text;
  EXPECT_NE(again.stderr_text.find("--force"), std::string::npos) << again.stderr_text;
  // The config names its URDF: inspect and fit need nothing else.
  expectRuns({"inspect", demoUrdf().string(), "--config", config.string()}, dir.path() / "inspect", "inspect --config");
  expectRuns({"fit", "--urdf", demoUrdf().string(), "--config", config.string(), "--out", (dir.path() / "D").string(),
              "--no-report", "--spheres-per-arm", "4"},
             dir.path() / "fit", "fit --config (init's)");
  expectRuns({"validate", "--spheres", (dir.path() / "D" / "spheres.yaml").string(), "--batch", "1", "--duration", "3",
              "--no-report", "--no-sequential-check", "--threads", "1"},
             dir.path() / "validate", "validate, config from the record");
  EXPECT_NE(readFile(dir.path() / "validate.stdout").find("home pose: configured (simulation.home)"), std::string::npos);
}

// An SRDF from `export --format srdf` names only links the URDF has, and has pairs of each
// kind that every robot has: neighbours on a joint.
void expectSrdfOfUrdfLinks(const fs::path& srdf, const fs::path& urdf) {
  const std::string text = readFile(srdf);
  const std::string urdf_text = readFile(urdf);
  const std::regex pair_line(R"re(<disable_collisions link1="([^"]+)" link2="([^"]+)" reason="(Adjacent|Default|Always|Never|User)"/>)re");
  int pairs = 0, adjacent = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pair_line); it != std::sregex_iterator(); ++it) {
    ++pairs;
    adjacent += (*it)[3] == "Adjacent";
    for (int k : {1, 2}) {
      const std::regex link("<link\\s+name\\s*=\\s*[\"']" + (*it)[k].str() + "[\"']");
      EXPECT_TRUE(std::regex_search(urdf_text, link)) << (*it)[k] << " is not a link of " << urdf;
    }
  }
  EXPECT_GT(pairs, 0) << text;
  EXPECT_GT(adjacent, 0) << text;
  EXPECT_EQ(pairs, static_cast<int>(std::count(text.begin(), text.end(), '\n')) - 4) << "a line that is not a pair";
}

// A spherized URDF that urdfdom's own check_urdf accepts, with nothing but spheres to
// collide (VAMP's code generator refuses any other collision geometry).
void expectSpheresOnlyUrdf(const fs::path& spherized, const fs::path& log) {
  const std::string text = readFile(spherized);
  const std::regex non_sphere(R"re(<collision\b(?:(?!</collision>)[\s\S])*?<(mesh|box|cylinder)\b)re");
  std::smatch found;
  EXPECT_FALSE(std::regex_search(text, found, non_sphere)) << found.str().substr(0, 300);
  EXPECT_NE(text.find("<sphere radius="), std::string::npos);
  if (std::system("command -v check_urdf > /dev/null 2>&1") != 0) {
    ADD_FAILURE() << "check_urdf is missing: scripts/setup.sh installs liburdfdom-tools";
    return;
  }
  const std::string command = "check_urdf '" + spherized.string() + "' > '" + log.string() + "' 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << readFile(log);
}

// export --format srdf and --format urdf from `spheres`, each checked as above.
void expectMoveItAndUrdfExports(const std::string& spheres, const fs::path& urdf, const fs::path& out, const fs::path& logs) {
  expectRuns({"export", "--spheres", spheres, "--format", "srdf", "--out", (out / "disabled.srdf").string()}, logs / "srdf",
             "export srdf");
  expectSrdfOfUrdfLinks(out / "disabled.srdf", urdf);
  expectRuns({"export", "--spheres", spheres, "--format", "urdf", "--out", (out / "spherized.urdf").string()},
             logs / "spherized", "export urdf");
  expectSpheresOnlyUrdf(out / "spherized.urdf", logs / "check_urdf.log");
}

// The real robots with no config, the newcomer's way: fit (a small budget, to keep CI short),
// then export, validate and report from the spheres file alone. The Panda has one arm:
// validate says so (exit 2) and the rest runs.
// The number in `column` (0 = the name) of the table row that starts with `row`; -1 if absent.
double tableCell(const std::string& table, const std::string& row, int column) {
  size_t at = table.find("\n" + row + " ");
  if (at == std::string::npos) return -1;
  std::istringstream line(table.substr(at + 1, table.find('\n', at + 1) - at - 1));
  std::string cell;
  for (int k = 0; k <= column && line >> cell; ++k) {
  }
  return std::stod(cell);
}

void newcomerPipeline(const fs::path& urdf, bool two_arms, const std::vector<std::string>& links_with_spheres = {}) {
  TempDir dir;
  const fs::path out = dir.path() / "D";
  expectRuns({"fit", "--urdf", urdf.string(), "--out", out.string(), "--no-report", "--spheres-per-arm", "6"},
             dir.path() / "fit", "fit " + urdf.string());
  const std::string spheres = (out / "spheres.yaml").string();
  const std::string text = readFile(spheres);
  for (const auto& link : links_with_spheres) EXPECT_NE(text.find("  \"" + link + "\":\n"), std::string::npos) << link;
  expectRuns({"export", "--spheres", spheres, "--format", "curobo", "--out", (out / "curobo.yml").string()},
             dir.path() / "curobo", "export curobo");
  expectRuns({"export", "--spheres", spheres, "--out", (out / "control_points.yaml").string()}, dir.path() / "ours",
             "export ours");
  expectMoveItAndUrdfExports(spheres, urdf, out, dir.path());
  const std::vector<std::string> validate{"validate", "--spheres", (out / "control_points.yaml").string(), "--batch", "2",
                                          "--duration", "5", "--no-report", "--threads", "1"};
  if (two_arms) {
    const CliResult r = runCli(validate, dir.path() / "validate");
    EXPECT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
    EXPECT_NE(r.stdout_text.find("home pose: "), std::string::npos) << r.stdout_text;
  } else {
    // One arm: simulated against its own body and links. The fingers ride on the hand's
    // frame (not static body spheres), and the arm's own link pairs are compared.
    const std::string control = readFile(out / "control_points.yaml");
    EXPECT_NE(control.find("intra_arm_pairs: true"), std::string::npos);
    for (const std::string finger : {"panda_leftfinger", "panda_rightfinger"})
      EXPECT_NE(control.find("      - {link: " + finger), std::string::npos) << finger << " not attached to the arm\n" << control;
    const CliResult r = runCli(validate, dir.path() / "validate");
    EXPECT_EQ(r.exit_code, 0) << r.stdout_text << r.stderr_text;
    EXPECT_NE(r.stdout_text.find("validate: 4 scenarios (2 standard"), std::string::npos) << r.stdout_text;
    EXPECT_NE(r.stdout_text.find("\nsolvable: "), std::string::npos) << r.stdout_text;
    EXPECT_EQ(tableCell(r.stdout_text, "guarded", 2), 0) << r.stdout_text;  // collisions
    expectRuns({"sim", "--spheres", spheres, "--duration", "3"}, dir.path() / "sim", "sim (default scenario: sweep)");
    // tune writes the one arm only (not the simulation's placeholder), and what it writes loads.
    const std::string tuned = (out / "tuned.yaml").string();
    expectRuns({"tune", "--spheres", (out / "control_points.yaml").string(), "--evaluations", "2", "--batch", "1",
                "--holdout-batch", "1", "--duration", "5", "--no-report", "--out", tuned},
               dir.path() / "tune", "tune");
    EXPECT_EQ(readFile(tuned).find("(none)"), std::string::npos);  // config::kPlaceholderArmName
    expectRuns({"sim", "--spheres", tuned, "--duration", "2"}, dir.path() / "sim_tuned", "sim on the tuned YAML");
  }
  expectRuns({"report", "--spheres", spheres, "--out", out.string(), "--threads", "1"}, dir.path() / "report", "report");
  EXPECT_TRUE(fs::exists(out / "report" / "index.html"));
}

TEST(UnconfiguredRobot, BaxterNewcomerPipeline) {
  SG_REQUIRE_ROBOT_FILE(urdf, "baxter/baxter_description/urdf/baxter.urdf");
  newcomerPipeline(urdf, true);
}

TEST(UnconfiguredRobot, DualUr10eNewcomerPipeline) {
  SG_REQUIRE_ROBOT_FILE(urdf, "dual_ur10e/dual_ur10e.urdf");
  newcomerPipeline(urdf, true);
}

TEST(UnconfiguredRobot, PandaNewcomerPipelineCoversBaseAndFingers) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  newcomerPipeline(urdf, false, {"base_link", "panda_leftfinger", "panda_rightfinger", "panda_link7"});
}

// The suite's own second robot, unlike the demo in every way issue 16 names: arms on a
// revolute torso joint, sides named by a suffix only, prismatic fingers, an open torso mesh.
TEST(UnconfiguredRobot, TorsoTwinNewcomerPipeline) {
  TempDir dir;
  const fs::path robot = dir.path() / "twin";
  expectRuns({"make-demo-robot", "--variant", "torso-twin", "--out", robot.string()}, dir.path() / "make", "make-demo-robot");
  const fs::path urdf = robot / "sg_torso_twin.urdf";
  const CliResult inspect = runCli({"inspect", urdf.string()}, dir.path() / "inspect");
  EXPECT_EQ(inspect.exit_code, 0) << inspect.stderr_text;
  EXPECT_NE(inspect.stdout_text.find("      fit: closed by filling 1 hole(s)\n"), std::string::npos) << inspect.stdout_text;
  const fs::path out = dir.path() / "D";
  expectRuns({"fit", "--urdf", urdf.string(), "--out", out.string(), "--no-report", "--spheres-per-arm", "8"},
             dir.path() / "fit", "fit");
  const std::string fit_log = readFile(dir.path() / "fit.stdout");
  EXPECT_NE(fit_log.find("arm left: torso → link7_l, tool tool_l"), std::string::npos) << fit_log;
  EXPECT_NE(fit_log.find("arm right: torso → link7_r, tool tool_r"), std::string::npos) << fit_log;
  EXPECT_NE(fit_log.find("body links (in no arm, with geometry): base, torso, finger_a_l, finger_b_l, finger_a_r, "
                         "finger_b_r"),
            std::string::npos)
      << fit_log;
  EXPECT_NE(fit_log.find("covers finger_a_joint_l's travel [0, 0.015] m"), std::string::npos) << fit_log;
  // The open torso is closed by filling its bottom, not replaced by its hull.
  const std::string metrics = readFile(out / "metrics.json");
  const size_t torso = metrics.find("\"torso\": {");
  ASSERT_NE(torso, std::string::npos) << metrics;
  const std::string torso_entry = metrics.substr(torso, metrics.find('}', torso) - torso);
  EXPECT_NE(torso_entry.find("\"solid\": \"holes filled\""), std::string::npos) << torso_entry;
  EXPECT_NE(torso_entry.find("\"certified_gap_bound\": 0.0"), std::string::npos) << torso_entry;

  const std::string spheres = (out / "spheres.yaml").string();
  expectRuns({"export", "--spheres", spheres, "--format", "curobo", "--out", (out / "curobo.yml").string()},
             dir.path() / "curobo", "export curobo");
  expectMoveItAndUrdfExports(spheres, urdf, out, dir.path());
  // The palm is bolted to the flange: MoveIt must not check that pair.
  EXPECT_NE(readFile(out / "disabled.srdf").find("link1=\"link7_l\" link2=\"palm_l\" reason=\"Adjacent\""),
            std::string::npos);
  const CliResult validate = runCli({"validate", "--spheres", spheres, "--batch", "6", "--duration", "6", "--no-report",
                                     "--threads", "1", "--seed", "3"},
                                    dir.path() / "validate");
  ASSERT_EQ(validate.exit_code, 0) << validate.stdout_text << validate.stderr_text;
  EXPECT_NE(validate.stdout_text.find("home pose: searched"), std::string::npos) << validate.stdout_text;
  EXPECT_EQ(tableCell(validate.stdout_text, "guarded", 2), 0) << validate.stdout_text;  // collisions
  // Success on the sequentially solvable runs: the fingers ride on the hands and the ground
  // truth has their meshes, so a scenario whose hands meet has no order that avoids contact.
  EXPECT_GE(tableCell(validate.stdout_text, "guarded", 9), 90.0) << validate.stdout_text;  // success(seq) [%]
  expectRuns({"report", "--spheres", spheres, "--out", out.string(), "--threads", "1"}, dir.path() / "report", "report");
  EXPECT_TRUE(fs::exists(out / "report" / "index.html"));
}

}  // namespace
}  // namespace sg::test
