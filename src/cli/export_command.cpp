// `sphereguard export`: the control-point YAML for the runtime, or the formats other tools
// read (cuRobo collision_spheres, a spherized URDF), from a control-point YAML or from the
// sphere set `fit` wrote.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "sphereguard/cli/commands.h"
#include "sphereguard/cli/console.h"
#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/control_document.h"
#include "sphereguard/config/curobo_spheres.h"
#include "sphereguard/config/spherized_urdf.h"
#include "sphereguard/config/srdf.h"
#include "sphereguard/model/curobo_export.h"
#include "sphereguard/model/moveit_pairs.h"
#include "sphereguard/model/robot_source.h"

namespace sg::cli {
namespace {

struct ExportOptions {
  std::string spheres;
  std::string format = "ours";
  std::string out;
  model::RobotSource robot;
  bool strict_hash = false;
  int pair_samples = 1000;
  unsigned seed = 1;
  std::string curobo_version = "2";
  bool keep_unfitted = false;
};

// The robot the spheres were fitted on (for the formats that name its links and joints).
robot::RobotModel loadRobotFor(const ExportOptions& options, const config::ControlDocument& model, bool load_meshes = true) {
  const std::string urdf = options.robot.urdf.empty() ? model.urdf : options.robot.urdf;
  if (urdf.empty() || !std::filesystem::is_regular_file(urdf))
    throw Error(ErrorKind::Usage, "--urdf", urdf,
                "--format " + options.format + " needs the robot's URDF and this one does not exist (give --urdf)");
  robot::LoadOptions load;
  load.package_dirs = model::parsePackageDirs(options.robot.package_dirs);
  load.load_meshes = load_meshes;
  return robot::RobotModel::load(urdf, load);
}

void writeSrdfFor(const ExportOptions& options, const config::ControlDocument& model) {
  const robot::RobotModel robot = loadRobotFor(options, model, /*load_meshes=*/false);  // names and elements only
  config::writeSrdf(options.out, model.robot_name, model::moveitDisabledPairs(robot, model),
                    "sphereguard export --format srdf: the link pairs whose spheres sphereguard never compares "
                    "(adjacent, in contact at the zero pose, always or never in contact over the sampled poses of the "
                    "arms, the joints outside them held at 0). "
                    "Merge these lines into the robot's MoveIt SRDF.");
}

void runExport(ExportOptions options) {
  std::vector<std::string> warnings;
  model::completeFromRecord(options.spheres, options.robot, warnings);
  model::BuildOptions build;
  build.pair_samples = options.pair_samples;
  build.pair_seed = options.seed;
  config::ControlDocument model =
      model::loadControlDocument(options.spheres, options.robot, build, options.strict_hash, warnings);
  if (options.format == "ours") {
    if (!options.robot.urdf.empty())
      model::recordSources(model, options.robot.urdf, options.robot.config, model::parsePackageDirs(options.robot.package_dirs),
                    options.out);
    config::writeControlYaml(options.out, model);
  } else if (options.format == "curobo") {
    const config::CuroboVersion version = config::parseCuroboVersion(options.curobo_version);
    const robot::RobotModel robot = loadRobotFor(options, model);
    writeFileAtomically(options.out, config::toCuroboRobotConfigYaml(model::curoboRobotConfig(robot, model), version));
  } else if (options.format == "curobo-spheres") {
    const robot::RobotModel robot = loadRobotFor(options, model);
    writeFileAtomically(options.out, config::toCuroboSpheresYaml(model::spheresOnUrdfLinks(robot, model), model.robot_name));
  } else if (options.format == "srdf") {
    writeSrdfFor(options, model);
  } else if (options.format == "xrdf") {
    const robot::RobotModel robot = loadRobotFor(options, model);
    writeFileAtomically(options.out, config::toXrdfYaml(model::xrdfDescription(robot, model)));
    const std::string extension = std::filesystem::path(options.out).extension().string();
    if (extension != ".xrdf" && extension != ".XRDF")
      warnings.push_back(options.out + ": cuRobo reads a file as XRDF only when its name ends in .xrdf");
  } else {
    const robot::RobotModel robot = loadRobotFor(options, model);
    const auto unfitted =
        config::writeSpherizedUrdf(options.out, robot.urdfPath(), model::spheresOnUrdfLinks(robot, model), options.keep_unfitted);
    if (!unfitted.empty()) {
      std::string list;
      for (const auto& l : unfitted) list += (list.empty() ? "" : ", ") + l;
      warnings.push_back(std::to_string(unfitted.size()) + " link(s) with collision geometry got no spheres: " +
                         (options.keep_unfitted ? "they keep it (--keep-unfitted): " : "their <collision> elements were "
                                                  "removed (--keep-unfitted keeps them): ") + list);
    }
  }
  std::cout << "exported " << model.robot_name << " (" << options.format << ") to " << options.out << "\n";
  printModelSummary(std::cout, model);
  printWarnings(warnings);
}

}  // namespace

void registerExportCommand(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export", "Write the control-point YAML, cuRobo config or spheres, XRDF, a spherized URDF or MoveIt's disabled pairs");
  cmd->description(
      "Write a robot's spheres in one of six formats:\n"
      "  ours    the control-point YAML the runtime controller loads (docs/control_points.md)\n"
      "  curobo  a complete cuRobo robot config (--curobo-version 2, the default, or 0.7: the two\n"
      "          loaders accept different keys): urdf_path, base_link, tool frames, the spheres on\n"
      "          each URDF link in its own frame, buffers, self_collision_ignore from the ignored\n"
      "          pairs, the joints outside the arms locked, cspace (docs/curobo.md)\n"
      "  curobo-spheres  the top-level collision_spheres file a cuRobo robot config can name\n"
      "  urdf    the source URDF with every <collision> replaced by <sphere>s on the link they\n"
      "          cover (links left without spheres lose theirs, with a warning; --keep-unfitted)\n"
      "  srdf    MoveIt <disable_collisions> of the link pairs sphereguard never compares, to\n"
      "          merge into the robot's SRDF (reasons Adjacent, Default, Always, Never, User);\n"
      "          Default and Always are judged on the spheres, which are larger than the meshes:\n"
      "          review those before MoveIt relies on them\n"
      "  xrdf    the XRDF robot description of cuRobo and Isaac Sim (format_version 1.0): c-space,\n"
      "          tool frames, the spheres as one geometry group for collision and self-collision,\n"
      "          buffers, ignored pairs; it is loaded with the robot's URDF (docs/curobo.md)\n"
      "--spheres is a control-point YAML (its source hash is checked against the URDF and\n"
      "meshes: a mismatch warns, or fails with --strict-hash, exit 9) or the spheres.yaml that\n"
      "`fit` wrote. Either records its URDF (and config): --urdf and --config override them.\n\n"
      "Examples:\n"
      "  sphereguard export --spheres out/panda/spheres.yaml --format curobo --out out/panda/curobo.yml\n"
      "  sphereguard export --spheres out/panda/spheres.yaml --format urdf --out out/panda/spherized.urdf\n"
      "  sphereguard export --spheres out/panda/spheres.yaml --format srdf --out out/panda/disabled.srdf\n"
      "  sphereguard export --spheres out/panda/spheres.yaml --format xrdf --out out/panda/panda.xrdf");
  cmd->add_option("--spheres", options->spheres, "Control-point YAML or fit's spheres.yaml")->required()->check(CLI::ExistingFile);
  cmd->add_option("--format", options->format, "ours | curobo | curobo-spheres | urdf | srdf | xrdf")
      ->check(CLI::IsMember({"ours", "curobo", "curobo-spheres", "urdf", "srdf", "xrdf"}))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Output file (written atomically)")->required();
  cmd->add_option("--urdf", options->robot.urdf,
                  "The robot's URDF (default: the one --spheres records)");
  cmd->add_option("--config", options->robot.config, "Robot config naming the arms (default: the one --spheres records, else the arms fit used)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--package-dir", options->robot.package_dirs, "PKG=DIR for package:// mesh paths (repeatable)");
  cmd->add_option("--curobo-version", options->curobo_version, "cuRobo loader --format curobo writes for: 2 | 0.7")
      ->check(CLI::IsMember({"2", "0.7"}))
      ->capture_default_str();
  cmd->add_flag("--keep-unfitted", options->keep_unfitted,
                "--format urdf: links with collision geometry but no spheres keep it (default: removed, with a warning)");
  cmd->add_flag("--strict-hash", options->strict_hash, "Fail (exit 9) when the URDF or meshes changed since the fit");
  cmd->add_option("--pair-samples", options->pair_samples, "Random poses for the ignored-pair search")->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the ignored-pair search")->capture_default_str();
  cmd->callback([options] { runExport(*options); });
}

}  // namespace sg::cli
