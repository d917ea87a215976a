// `sphereguard export`: the control-point YAML for the runtime, or the formats other tools
// read (cuRobo collision_spheres, a spherized URDF), from a control-point YAML or from the
// sphere set `fit` wrote.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/control_model_source.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "config/control_yaml.h"
#include "config/curobo_spheres.h"
#include "config/source_hash.h"
#include "config/spherized_urdf.h"
#include "fit/sphere_set_io.h"

namespace sg::cli {
namespace {

struct ExportOptions {
  std::string spheres;
  std::string format = "ours";
  std::string out;
  RobotSource robot;
  bool strict_hash = false;
  int pair_samples = 1000;
  unsigned seed = 1;
};

config::ControlModel loadModel(const ExportOptions& options, std::vector<std::string>& warnings) {
  if (isControlYaml(options.spheres)) {
    config::ControlModel model = config::readControlYaml(options.spheres);
    if (options.strict_hash)
      config::requireSourceHash(model, options.robot.urdf);
    else if (auto warning = config::checkSourceHash(model, options.robot.urdf))
      warnings.push_back(*warning);
    return model;
  }
  const fit::SphereSet set = readFitSpheres(options.spheres);
  const LoadedRobot robot = loadRobotSource(options.robot);
  BuildOptions build;
  build.pair_samples = options.pair_samples;
  build.pair_seed = options.seed;
  build.warnings = &warnings;
  return buildControlModel(robot.model, robotConfigFor(robot, set), set, build);
}

void runExport(ExportOptions options) {
  completeFromRecord(options.spheres, options.robot);
  std::vector<std::string> warnings;
  config::ControlModel model = loadModel(options, warnings);
  if (options.format == "ours") {
    if (!options.robot.urdf.empty())
      recordSources(model, options.robot.urdf, options.robot.config, parsePackageDirs(options.robot.package_dirs),
                    options.out);
    config::writeControlYaml(options.out, model);
  } else if (options.format == "curobo") {
    config::writeCuroboSpheres(options.out, model);
  } else {
    const std::filesystem::path urdf = std::filesystem::path(options.robot.urdf.empty() ? model.urdf : options.robot.urdf);
    if (!std::filesystem::is_regular_file(urdf))
      throw Error(ErrorKind::Usage, "--urdf", urdf.string(),
                  "the source URDF is needed for --format urdf and this one does not exist (give --urdf)");
    const auto unfitted = config::writeSpherizedUrdf(options.out, urdf, model);
    if (!unfitted.empty()) {
      std::string list;
      for (const auto& l : unfitted) list += (list.empty() ? "" : ", ") + l;
      warnings.push_back(std::to_string(unfitted.size()) + " link(s) without spheres keep their collision geometry: " + list);
    }
  }
  std::cout << "exported " << model.robot_name << " (" << options.format << ") to " << options.out << "\n";
  printModelSummary(std::cout, model);
  printWarnings(warnings);
}

}  // namespace

void registerExportCommand(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export", "Write the control-point YAML, cuRobo spheres or a spherized URDF");
  cmd->description(
      "Write a robot's spheres in one of three formats:\n"
      "  ours    the control-point YAML the runtime controller loads (docs/control_points.md)\n"
      "  curobo  robot_cfg.kinematics.collision_spheres for cuRobo (link -> {center, radius})\n"
      "  urdf    the source URDF with each fitted link's <collision> replaced by <sphere>s\n"
      "--spheres is a control-point YAML (its source hash is checked against the URDF and\n"
      "meshes: a mismatch warns, or fails with --strict-hash, exit 9) or the spheres.yaml that\n"
      "`fit` wrote. Either records its URDF (and config): --urdf and --config override them.\n\n"
      "Examples:\n"
      "  sphereguard export --spheres out/panda/spheres.yaml --format curobo --out out/panda/curobo.yml\n"
      "  sphereguard export --spheres out/panda/spheres.yaml --format urdf --out out/panda/spherized.urdf");
  cmd->add_option("--spheres", options->spheres, "Control-point YAML or fit's spheres.yaml")->required()->check(CLI::ExistingFile);
  cmd->add_option("--format", options->format, "ours | curobo | urdf")
      ->check(CLI::IsMember({"ours", "curobo", "urdf"}))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Output file (written atomically)")->required();
  cmd->add_option("--urdf", options->robot.urdf,
                  "The robot's URDF (default: the one --spheres records)");
  cmd->add_option("--config", options->robot.config, "Robot config naming the arms (default: the one --spheres records, else the arms fit used)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--package-dir", options->robot.package_dirs, "PKG=DIR for package:// mesh paths (repeatable)");
  cmd->add_flag("--strict-hash", options->strict_hash, "Fail (exit 9) when the URDF or meshes changed since the fit");
  cmd->add_option("--pair-samples", options->pair_samples, "Random poses for the ignored-pair search")->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the ignored-pair search")->capture_default_str();
  cmd->callback([options] { runExport(*options); });
}

}  // namespace sg::cli
