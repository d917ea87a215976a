#include "cli/control_model_source.h"

#include <iostream>
#include <map>
#include <optional>

#include <yaml-cpp/yaml.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "fit/sphere_set_io.h"
#include "sim/home_check.h"

namespace sg::cli {

std::map<std::string, std::filesystem::path> parsePackageDirs(const std::vector<std::string>& entries) {
  std::map<std::string, std::filesystem::path> dirs;
  for (const auto& entry : entries) {
    const auto eq = entry.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == entry.size())
      throw Error(ErrorKind::Usage, "--package-dir", entry,
                  "expected PKG=DIR, e.g. baxter_description=/opt/ros/baxter_description");
    dirs[entry.substr(0, eq)] = entry.substr(eq + 1);
  }
  return dirs;
}

bool isControlYaml(const std::filesystem::path& path) {
  try {
    const YAML::Node root = YAML::Load(readFile(path));
    return !(root.IsMap() && root["format"].IsScalar() && root["format"].Scalar() == "sphereguard-spheres");
  } catch (const YAML::Exception&) {
    return true;  // let the strict reader report the syntax error with its line
  }
}

fit::SphereSet readFitSpheres(const std::filesystem::path& spheres) {
  // Read once: the spheres parsed are the text whose hash is checked against metrics.json.
  const std::string text = readFile(spheres);
  fit::SphereSet set = fit::readOurSpheresText(text, spheres.string());
  const std::filesystem::path metrics = spheres.parent_path() / "metrics.json";
  if (std::filesystem::is_regular_file(metrics) && !fit::readMetricsJson(metrics, set, text))
    printWarnings({metrics.string() + ": spheres_yaml_sha256: describes another spheres.yaml (a fit interrupted "
                   "between writing the two?); its metrics are not used: run fit again"});
  return set;
}

void acceptFitSphereSets(sim::SimSetupOptions& setup) {
  setup.is_control_yaml = isControlYaml;
  setup.build_model = [](const robot::RobotModel& robot, const robot::RobotConfig* config,
                         const std::filesystem::path& spheres) {
    const fit::SphereSet set = readFitSpheres(spheres);
    std::vector<std::string> warnings;
    BuildOptions build;
    build.warnings = &warnings;
    config::ControlModel model =
        buildControlModel(robot, config ? *config : proposeRobotConfig(robot), set, build);
    printWarnings(warnings);
    return model;
  };
}

LoadedRobot loadRobotSource(const RobotSource& source) {
  std::optional<robot::RobotConfig> config;
  if (!source.config.empty()) config = robot::loadRobotConfig(source.config);
  std::filesystem::path urdf = source.urdf;
  if (urdf.empty() && config && config->urdf) urdf = *config->urdf;
  if (urdf.empty()) throw Error(ErrorKind::Usage, "--urdf", "", "needed (the robot config names no urdf)");
  robot::LoadOptions load;
  load.package_dirs = parsePackageDirs(source.package_dirs);
  robot::RobotModel model = robot::RobotModel::load(urdf, load);
  if (config) {
    robot::checkRobotConfigAgainst(*config, model);
    return {std::move(model), std::move(*config)};
  }
  robot::RobotConfig proposed = proposeRobotConfig(model);
  return {std::move(model), std::move(proposed)};
}

void printModelSummary(std::ostream& out, const config::ControlModel& model) {
  for (const auto& arm : model.arms)
    out << "  arm " << arm.name << ": " << arm.chain.baseLink() << " -> " << arm.chain.tipLink() << ", "
        << arm.chain.dof() << " joints, " << arm.spheres.size() << " control spheres\n";
  out << "  body: " << model.body.size() << " static spheres on " << model.body_links.size() << " links\n";
  std::map<std::string, int> reasons;
  for (const auto& p : model.ignored_pairs) ++reasons[p.reason];
  out << "  ignored link pairs: " << model.ignored_pairs.size();
  std::string sep = " (";
  for (const auto& [reason, count] : reasons) {
    out << sep << count << " " << reason;
    sep = ", ";
  }
  out << (reasons.empty() ? "" : ")") << "\n";
}

void printWarnings(const std::vector<std::string>& warnings) {
  std::cout.flush();
  for (const auto& w : warnings) std::cerr << "sphereguard: warning: " << w << "\n";
}

void warnIfRepulsingAtHome(const config::ControlModel& model, const sim::ScenarioSet& scenarios) {
  if (const auto repulsion = sim::repulsionAtHome(model, scenarios)) printWarnings({sim::homeRepulsionWarning(*repulsion)});
}

}  // namespace sg::cli
