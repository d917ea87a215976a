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
};

struct LoadedRobot {
  robot::RobotModel model;
  robot::RobotConfig config;
};

// The --package-dir PKG=DIR options of every command; throws sg::Error(Usage) on a bad entry.
std::map<std::string, std::filesystem::path> parsePackageDirs(const std::vector<std::string>& entries);

// Throws sg::Error(Usage) when neither --urdf nor the config names a URDF.
LoadedRobot loadRobotSource(const RobotSource& source);

// A control-point YAML names its format; fit's sphere set names "sphereguard-spheres".
bool isControlYaml(const std::filesystem::path& path);

// fit's spheres.yaml with the metrics of the metrics.json beside it (when there is one and
// it describes this spheres.yaml; a stale one is ignored with a warning).
fit::SphereSet readFitSpheres(const std::filesystem::path& spheres);

// sim, validate, audit and tune accept fit's spheres.yaml as well as a control-point YAML:
// this sets the setup's callbacks that build the control model from it (with the config's
// arms, or arms proposed from the URDF), printing the builder's warnings.
void acceptFitSphereSets(sim::SimSetupOptions& setup);

// "arm left: 7 joints, 24 spheres; body: 3 spheres; ignored pairs: 12 adjacent, ..."
void printModelSummary(std::ostream& out, const config::ControlModel& model);
void printWarnings(const std::vector<std::string>& warnings);

// sim, validate and tune: warns when some sphere pair already repels at the home pose.
void warnIfRepulsingAtHome(const config::ControlModel& model, const sim::ScenarioSet& scenarios);

}  // namespace sg::cli
