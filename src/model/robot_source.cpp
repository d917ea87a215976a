#include "sphereguard/model/robot_source.h"

#include <map>
#include <optional>

#include <yaml-cpp/yaml.h>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/common/sha256.h"
#include "sphereguard/config/control_document.h"
#include "sphereguard/config/source_hash.h"
#include "sphereguard/fit/sphere_set_io.h"

namespace sg::model {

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

fit::SphereSet readFitSpheres(const std::filesystem::path& spheres, std::vector<std::string>& warnings) {
  // Read once: the spheres parsed are the text whose hash is checked against metrics.json.
  const std::string text = readFile(spheres);
  fit::SphereSet set = fit::readOurSpheresText(text, spheres.string());
  const std::filesystem::path metrics = spheres.parent_path() / "metrics.json";
  if (std::filesystem::is_regular_file(metrics) && !fit::readMetricsJson(metrics, set, text))
    warnings.push_back(metrics.string() + ": spheres_yaml_sha256: describes another spheres.yaml (a fit interrupted "
                       "between writing the two?); its metrics are not used: run fit again");
  return set;
}

namespace {

namespace fs = std::filesystem;

fs::path resolveRecorded(const std::string& recorded, const fs::path& folder) {
  if (recorded.empty()) return {};
  const fs::path path(recorded);
  if (path.is_absolute()) return path;
  const fs::path beside = (folder / path).lexically_normal();
  if (!fs::exists(beside) && fs::exists(path)) return path;  // an older file: relative to the working folder
  return beside;
}

void warnIfChanged(const fs::path& file, const std::string& recorded_sha256, const std::string& what,
                   std::vector<std::string>& warnings) {
  if (recorded_sha256.empty() || !fs::is_regular_file(file)) return;
  if (sha256HexOfFile(file) != recorded_sha256)
    warnings.push_back(file.string() + ": the " + what + " changed since the fit (its SHA-256 differs from the one the "
                       "spheres file records): fit again if its geometry or joints changed");
}

}  // namespace

robot::RobotConfig configForUnconfiguredFit(const robot::RobotModel& robot, const fit::SphereSet& set) {
  robot::RobotConfig config = proposeRobotConfig(robot);
  if (!set.robot || set.robot->arms.empty()) return config;
  config.arms.clear();
  for (const auto& arm : set.robot->arms) config.arms.push_back({arm.name, arm.base, arm.tip, arm.tool});
  config.body_links = set.robot->body_links;
  robot::checkRobotConfigAgainst(config, robot);
  return config;
}

RecordedRobot recordedRobot(const fs::path& spheres) {
  RecordedRobot recorded;
  const fs::path folder = spheres.parent_path();
  if (isControlYaml(spheres)) {
    const config::ControlDocument model = config::readControlDocument(spheres);
    recorded.urdf = resolveRecorded(model.urdf, folder);
    recorded.config = resolveRecorded(model.robot_config, folder);
    for (const auto& [package, dir] : model.package_dirs)
      recorded.package_dirs.push_back(package + "=" + resolveRecorded(dir, folder).string());
    return recorded;
  }
  const fit::SphereSet set = fit::readOurSpheres(spheres);
  if (!set.robot) return recorded;
  recorded.urdf = resolveRecorded(set.robot->urdf, folder);
  recorded.config = resolveRecorded(set.robot->config, folder);
  recorded.urdf_sha256 = set.robot->urdf_sha256;
  recorded.config_sha256 = set.robot->config_sha256;
  for (const auto& [package, dir] : set.robot->package_dirs)
    recorded.package_dirs.push_back(package + "=" + resolveRecorded(dir, folder).string());
  return recorded;
}

void completeFromRecord(const fs::path& spheres, RobotSource& source, std::vector<std::string>& warnings) {
  if (spheres.empty() || !fs::is_regular_file(spheres)) return;
  if (!source.urdf.empty() && !source.config.empty()) return;
  const RecordedRobot recorded = recordedRobot(spheres);
  if (source.urdf.empty() && !recorded.urdf.empty()) {
    // Not there: said, and left to the commands that need a URDF to fail on ("--urdf: needed").
    if (!fs::is_regular_file(recorded.urdf)) {
      source.missing_urdf = spheres.string() + " records " + recorded.urdf.string() + ", which is not there";
    } else {
      source.urdf = recorded.urdf.string();
      warnIfChanged(recorded.urdf, recorded.urdf_sha256, "URDF", warnings);
    }
  }
  if (source.config.empty() && !recorded.config.empty()) {
    if (!fs::is_regular_file(recorded.config))
      throw Error(ErrorKind::Usage, spheres.string(), "robot config",
                  "records " + recorded.config.string() + ", which is not there (moved? give --config)");
    source.config = recorded.config.string();
    warnIfChanged(recorded.config, recorded.config_sha256, "robot config", warnings);
  }
  for (const auto& entry : recorded.package_dirs) {
    const std::string package = entry.substr(0, entry.find('='));
    bool given = false;
    for (const auto& mine : source.package_dirs) given = given || mine.substr(0, mine.find('=')) == package;
    if (!given) source.package_dirs.push_back(entry);
  }
}

std::string pathRecordedIn(const fs::path& path, const fs::path& out_folder) {
  if (path.empty()) return "";
  const fs::path absolute = fs::absolute(path).lexically_normal();
  // A file named without a folder ("--out cp.yaml") is in the working folder.
  const fs::path folder = out_folder.empty() ? fs::current_path() : fs::absolute(out_folder);
  const fs::path relative = absolute.lexically_relative(folder.lexically_normal());
  return (relative.empty() ? absolute : relative).generic_string();
}

fit::RobotRecord fitRobotRecord(const std::filesystem::path& urdf, const std::filesystem::path& config,
                                const std::map<std::string, std::filesystem::path>& package_dirs,
                                const std::vector<robot::ArmSpec>& arms, robot::GeometryKind geometry,
                                const std::vector<std::string>& body_links, const std::filesystem::path& out_folder) {
  fit::RobotRecord record;
  record.urdf = pathRecordedIn(urdf, out_folder);
  record.urdf_sha256 = sha256HexOfFile(urdf);
  if (!config.empty()) {
    record.config = pathRecordedIn(config, out_folder);
    record.config_sha256 = sha256HexOfFile(config);
  }
  record.geometry = robot::geometryKindName(geometry);
  for (const auto& [package, dir] : package_dirs) record.package_dirs.emplace_back(package, pathRecordedIn(dir, out_folder));
  for (const auto& arm : arms) record.arms.push_back({arm.name, arm.base, arm.tip, arm.tool});
  record.body_links = body_links;
  return record;
}

void recordSources(config::ControlDocument& model, const fs::path& urdf, const fs::path& config,
                   const std::map<std::string, fs::path>& package_dirs, const fs::path& out_file) {
  const fs::path folder = out_file.parent_path();
  if (!urdf.empty()) model.urdf = pathRecordedIn(urdf, folder);
  model.robot_config = pathRecordedIn(config, folder);
  model.package_dirs.clear();
  for (const auto& [package, dir] : package_dirs) model.package_dirs.emplace_back(package, pathRecordedIn(dir, folder));
}

robot::RobotConfig robotConfigFor(const LoadedRobot& robot, const fit::SphereSet& set) {
  return robot.configured ? robot.config : configForUnconfiguredFit(robot.model, set);
}

LoadedRobot loadRobotSource(const RobotSource& source) {
  std::optional<robot::RobotConfig> config;
  if (!source.config.empty()) config = robot::loadRobotConfig(source.config);
  std::filesystem::path urdf = source.urdf;
  if (urdf.empty() && config && config->urdf) urdf = *config->urdf;
  if (urdf.empty())
    throw Error(ErrorKind::Usage, "--urdf", "",
                source.missing_urdf.empty() ? "needed (neither the spheres file nor the robot config names one)"
                                            : "needed: " + source.missing_urdf + " (moved? give --urdf)");
  robot::LoadOptions load;
  load.package_dirs = parsePackageDirs(source.package_dirs);
  robot::RobotModel model = robot::RobotModel::load(urdf, load);
  if (config) {
    robot::checkRobotConfigAgainst(*config, model);
    return {std::move(model), std::move(*config), true};
  }
  robot::RobotConfig proposed = proposeRobotConfig(model);
  return {std::move(model), std::move(proposed), false};
}

config::ControlDocument loadControlDocument(const std::filesystem::path& spheres, const RobotSource& robot,
                                            const BuildOptions& build, bool strict_hash,
                                            std::vector<std::string>& warnings) {
  if (isControlYaml(spheres)) {
    config::ControlDocument document = config::readControlDocument(spheres);
    if (strict_hash)
      config::requireSourceHash(document, robot.urdf);
    else if (auto warning = config::checkSourceHash(document, robot.urdf))
      warnings.push_back(*warning);
    return document;
  }
  const fit::SphereSet set = readFitSpheres(spheres, warnings);
  const LoadedRobot loaded = loadRobotSource(robot);
  BuildOptions with_warnings = build;
  with_warnings.warnings = &warnings;
  return buildControlModel(loaded.model, robotConfigFor(loaded, set), set, with_warnings);
}

}  // namespace sg::model
