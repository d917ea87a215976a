#pragma once
// Where a command's robot comes from (--urdf, --config, --package-dir, or what a spheres file
// records), loading it and its config for buildControlModel, and the files a fit wrote.
// Warnings (a recorded file that changed since the fit, stale metrics) go to `warnings`:
// the caller says them.
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/model/control_model_builder.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::model {

struct RobotSource {
  std::string urdf;                        // --urdf ("" = the config's urdf)
  std::string config;                      // --config ("" = arms proposed from the URDF)
  std::vector<std::string> package_dirs;   // --package-dir PKG=DIR
  std::string missing_urdf;                // completeFromRecord: "S records U, which is not there" ("" = none)
};

struct LoadedRobot {
  robot::RobotModel model;
  robot::RobotConfig config;  // the config given, else one proposed from the URDF
  bool configured = false;    // a config was given
};

// The --package-dir PKG=DIR options of every command; throws sg::Error(Usage) on a bad entry.
std::map<std::string, std::filesystem::path> parsePackageDirs(const std::vector<std::string>& entries);

// Throws sg::Error(Usage) when neither --urdf nor the config names a URDF.
LoadedRobot loadRobotSource(const RobotSource& source);

// What a --spheres file records about its robot, resolved against the file's folder: fit's
// spheres.yaml (its `robot:` section) or a control-point YAML (urdf, robot_config,
// package_dirs). Empty fields: not recorded. A recorded path that is not there relative to
// the file but is relative to the working folder (control-point YAMLs written before paths
// were relative to the file) is taken from there.
struct RecordedRobot {
  std::filesystem::path urdf, config;
  std::string urdf_sha256, config_sha256;  // fit's spheres.yaml only
  std::vector<std::string> package_dirs;   // PKG=DIR
};
RecordedRobot recordedRobot(const std::filesystem::path& spheres);

// Fills the --urdf, --config and --package-dir that the user left out from what `spheres`
// records, warning when a recorded file changed since (its hash). Flags given win.
void completeFromRecord(const std::filesystem::path& spheres, RobotSource& source, std::vector<std::string>& warnings);

// A path as a file in `out_folder` records it: relative to that folder (absolute when on
// another root).
std::string pathRecordedIn(const std::filesystem::path& path, const std::filesystem::path& out_folder);

// What fit's spheres.yaml in `out_folder` records of its robot, so that later commands find
// it from that file alone: the URDF and config (empty: none) relative to the folder, with
// their SHA-256, the geometry, the package folders, the arms fit used and its body links.
fit::RobotRecord fitRobotRecord(const std::filesystem::path& urdf, const std::filesystem::path& config,
                                const std::map<std::string, std::filesystem::path>& package_dirs,
                                const std::vector<robot::ArmSpec>& arms, robot::GeometryKind geometry,
                                const std::vector<std::string>& body_links, const std::filesystem::path& out_folder);

// Before a control-point YAML is written to `out_file`: its urdf, robot_config and
// package_dirs as that file records them (relative to its folder).
void recordSources(config::ControlDocument& model, const std::filesystem::path& urdf, const std::filesystem::path& config,
                   const std::map<std::string, std::filesystem::path>& package_dirs, const std::filesystem::path& out_file);

// The config to build a control model of `set` with: the one given, else the arms and
// body links that fit recorded in the spheres.yaml, else the proposed one.
robot::RobotConfig robotConfigFor(const LoadedRobot& robot, const fit::SphereSet& set);

// A robot config for a fit's spheres.yaml built without --config: the arms and body links
// fit recorded (so that the names are the fit's), else proposed from the URDF.
robot::RobotConfig configForUnconfiguredFit(const robot::RobotModel& robot, const fit::SphereSet& set);

// A control-point YAML names its format; fit's sphere set names "sphereguard-spheres".
bool isControlYaml(const std::filesystem::path& path);

// The control-point document of a --spheres file: a control-point YAML as read, its source
// hash checked against `robot.urdf` (else the URDF it records): a mismatch warns, or throws
// sg::Error(HashMismatch) when `strict_hash`; or fit's spheres.yaml built into one on the
// robot `robot` names (robotConfigFor).
config::ControlDocument loadControlDocument(const std::filesystem::path& spheres, const RobotSource& robot,
                                            const BuildOptions& build, bool strict_hash,
                                            std::vector<std::string>& warnings);

// fit's spheres.yaml with the metrics of the metrics.json beside it (when there is one and
// it describes this spheres.yaml; a stale one is ignored with a warning).
fit::SphereSet readFitSpheres(const std::filesystem::path& spheres, std::vector<std::string>& warnings);

}  // namespace sg::model
