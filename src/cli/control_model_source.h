#pragma once
// Shared by the commands that load a robot (--urdf, --config, --package-dir): loading a robot and its config for buildControlModel,
// and printing what a built control model holds.
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "cli/control_model_builder.h"
#include "sim/sim_setup.h"

namespace sg::sim {
class ScenarioSet;
}

namespace sg::cli {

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
void completeFromRecord(const std::filesystem::path& spheres, RobotSource& source);
void completeFromRecord(sim::SimSetupOptions& setup);

// sim::loadSimSetup after completeFromRecord: what sim, validate, audit and tune load.
sim::SimSetup loadRecordedSimSetup(sim::SimSetupOptions options);

// A path as a file in `out_folder` records it: relative to that folder (absolute when on
// another root).
std::string pathRecordedIn(const std::filesystem::path& path, const std::filesystem::path& out_folder);

// Before a control-point YAML is written to `out_file`: its urdf, robot_config and
// package_dirs as that file records them (relative to its folder).
void recordSources(config::ControlModel& model, const std::filesystem::path& urdf, const std::filesystem::path& config,
                   const std::map<std::string, std::filesystem::path>& package_dirs, const std::filesystem::path& out_file);

// The config to build a control model of `set` with: the one given, else the arms and
// body links that fit recorded in the spheres.yaml, else the proposed one.
robot::RobotConfig robotConfigFor(const LoadedRobot& robot, const fit::SphereSet& set);

// A control-point YAML names its format; fit's sphere set names "sphereguard-spheres".
bool isControlYaml(const std::filesystem::path& path);

// fit's spheres.yaml with the metrics of the metrics.json beside it (when there is one and
// it describes this spheres.yaml; a stale one is ignored with a warning).
fit::SphereSet readFitSpheres(const std::filesystem::path& spheres);

// sim, validate, audit and tune accept fit's spheres.yaml as well as a control-point YAML:
// this sets the setup's callbacks that build the control model from it (with the config's
// arms, else the arms the spheres.yaml records, else arms proposed from the URDF),
// printing the builder's warnings.
void acceptFitSphereSets(sim::SimSetupOptions& setup);

// "arm left: 7 joints, 24 spheres; body: 3 spheres; ignored pairs: 12 adjacent, ..."
void printModelSummary(std::ostream& out, const config::ControlModel& model);
void printWarnings(const std::vector<std::string>& warnings);

// sim, validate and tune: prints where the home pose came from; warns when some sphere pair
// already repels there.
void warnIfRepulsingAtHome(const config::ControlModel& model, const sim::ScenarioSet& scenarios);

}  // namespace sg::cli
